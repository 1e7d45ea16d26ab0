<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T22:09:59.501219+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="four_way.nod.xml"/>
        <edge-files value="four_way.edg.xml"/>
        <connection-files value="four_way.con.xml"/>
    </input>

    <output>
        <output-file value="four_way.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
        <junctions.internal-link-detail value="12"/>
    </junctions>

    <report>
        <verbose value="false"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" junctionLinkDetail="12" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-250.00,-250.00,250.00,250.00" origBoundary="-250.00,-250.00,250.00,250.00" projParameter="!"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="9.85" length="22.06" width="3.20" shape="-6.00,19.60 -6.11,17.24 -6.45,15.10 -7.01,13.19 -7.80,11.51 -8.81,10.05 -10.05,8.81 -11.51,7.80 -13.19,7.01 -15.10,6.45 -17.24,6.11 -19.60,6.00"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" speed="13.89" length="39.20" width="3.20" shape="-6.00,19.60 -6.00,-19.60"/>
        <lane id=":C_1_1" index="1" speed="13.89" length="39.20" width="3.20" shape="-2.80,19.60 -2.80,-19.60"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" speed="12.53" length="13.80" width="3.20" shape="-2.80,19.60 -2.61,15.71 -2.06,12.20 -1.13,9.05 0.16,6.27"/>
    </edge>
    <edge id=":C_16" function="internal">
        <lane id=":C_16_0" index="0" speed="12.53" length="22.53" width="3.20" shape="0.16,6.27 1.83,3.86 3.86,1.83 6.27,0.16 9.05,-1.13 12.20,-2.06 15.71,-2.61 19.60,-2.80"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" speed="9.85" length="22.06" width="3.20" shape="19.60,6.00 17.24,6.11 15.10,6.45 13.19,7.01 11.51,7.80 10.05,8.81 8.81,10.05 7.80,11.51 7.01,13.19 6.45,15.10 6.11,17.24 6.00,19.60"/>
    </edge>
    <edge id=":C_5" function="internal">
        <lane id=":C_5_0" index="0" speed="13.89" length="39.20" width="3.20" shape="19.60,6.00 -19.60,6.00"/>
        <lane id=":C_5_1" index="1" speed="13.89" length="39.20" width="3.20" shape="19.60,2.80 -19.60,2.80"/>
    </edge>
    <edge id=":C_7" function="internal">
        <lane id=":C_7_0" index="0" speed="12.53" length="36.33" width="3.20" shape="19.60,2.80 15.71,2.61 12.20,2.06 9.05,1.13 6.27,-0.16 3.86,-1.83 1.83,-3.86 0.16,-6.27 -1.13,-9.05 -2.06,-12.20 -2.61,-15.71 -2.80,-19.60"/>
    </edge>
    <edge id=":C_8" function="internal">
        <lane id=":C_8_0" index="0" speed="9.85" length="22.06" width="3.20" shape="6.00,-19.60 6.11,-17.24 6.45,-15.10 7.01,-13.19 7.80,-11.51 8.81,-10.05 10.05,-8.81 11.51,-7.80 13.19,-7.01 15.10,-6.45 17.24,-6.11 19.60,-6.00"/>
    </edge>
    <edge id=":C_9" function="internal">
        <lane id=":C_9_0" index="0" speed="13.89" length="39.20" width="3.20" shape="6.00,-19.60 6.00,19.60"/>
        <lane id=":C_9_1" index="1" speed="13.89" length="39.20" width="3.20" shape="2.80,-19.60 2.80,19.60"/>
    </edge>
    <edge id=":C_11" function="internal">
        <lane id=":C_11_0" index="0" speed="12.53" length="13.80" width="3.20" shape="2.80,-19.60 2.61,-15.71 2.06,-12.20 1.13,-9.05 -0.16,-6.27"/>
    </edge>
    <edge id=":C_17" function="internal">
        <lane id=":C_17_0" index="0" speed="12.53" length="22.53" width="3.20" shape="-0.16,-6.27 -1.83,-3.86 -3.86,-1.83 -6.27,-0.16 -9.05,1.13 -12.20,2.06 -15.71,2.61 -19.60,2.80"/>
    </edge>
    <edge id=":C_12" function="internal">
        <lane id=":C_12_0" index="0" speed="9.85" length="22.06" width="3.20" shape="-19.60,-6.00 -17.24,-6.11 -15.10,-6.45 -13.19,-7.01 -11.51,-7.80 -10.05,-8.81 -8.81,-10.05 -7.80,-11.51 -7.01,-13.19 -6.45,-15.10 -6.11,-17.24 -6.00,-19.60"/>
    </edge>
    <edge id=":C_13" function="internal">
        <lane id=":C_13_0" index="0" speed="13.89" length="39.20" width="3.20" shape="-19.60,-6.00 19.60,-6.00"/>
        <lane id=":C_13_1" index="1" speed="13.89" length="39.20" width="3.20" shape="-19.60,-2.80 19.60,-2.80"/>
    </edge>
    <edge id=":C_15" function="internal">
        <lane id=":C_15_0" index="0" speed="12.53" length="36.33" width="3.20" shape="-19.60,-2.80 -15.71,-2.61 -12.20,-2.06 -9.05,-1.13 -6.27,0.16 -3.86,1.83 -1.83,3.86 -0.16,6.27 1.13,9.05 2.06,12.20 2.61,15.71 2.80,19.60"/>
    </edge>

    <edge id="C2E" from="C" to="E" priority="1">
        <lane id="C2E_0" index="0" speed="13.89" length="230.40" width="3.20" shape="19.60,-6.00 250.00,-6.00"/>
        <lane id="C2E_1" index="1" speed="13.89" length="230.40" width="3.20" shape="19.60,-2.80 250.00,-2.80"/>
        <lane id="C2E_2" index="2" disallow="all" speed="13.89" length="230.40" width="1.20" shape="19.60,-0.60 250.00,-0.60"/>
    </edge>
    <edge id="C2N" from="C" to="N" priority="2">
        <lane id="C2N_0" index="0" speed="13.89" length="230.40" width="3.20" shape="6.00,19.60 6.00,250.00"/>
        <lane id="C2N_1" index="1" speed="13.89" length="230.40" width="3.20" shape="2.80,19.60 2.80,250.00"/>
        <lane id="C2N_2" index="2" disallow="all" speed="13.89" length="230.40" width="1.20" shape="0.60,19.60 0.60,250.00"/>
    </edge>
    <edge id="C2S" from="C" to="S" priority="2">
        <lane id="C2S_0" index="0" speed="13.89" length="230.40" width="3.20" shape="-6.00,-19.60 -6.00,-250.00"/>
        <lane id="C2S_1" index="1" speed="13.89" length="230.40" width="3.20" shape="-2.80,-19.60 -2.80,-250.00"/>
        <lane id="C2S_2" index="2" disallow="all" speed="13.89" length="230.40" width="1.20" shape="-0.60,-19.60 -0.60,-250.00"/>
    </edge>
    <edge id="C2W" from="C" to="W" priority="1">
        <lane id="C2W_0" index="0" speed="13.89" length="230.40" width="3.20" shape="-19.60,6.00 -250.00,6.00"/>
        <lane id="C2W_1" index="1" speed="13.89" length="230.40" width="3.20" shape="-19.60,2.80 -250.00,2.80"/>
        <lane id="C2W_2" index="2" disallow="all" speed="13.89" length="230.40" width="1.20" shape="-19.60,0.60 -250.00,0.60"/>
    </edge>
    <edge id="E2C" from="E" to="C" priority="1">
        <lane id="E2C_0" index="0" speed="13.89" length="230.40" width="3.20" shape="250.00,6.00 19.60,6.00"/>
        <lane id="E2C_1" index="1" speed="13.89" length="230.40" width="3.20" shape="250.00,2.80 19.60,2.80"/>
        <lane id="E2C_2" index="2" disallow="all" speed="13.89" length="230.40" width="1.20" shape="250.00,0.60 19.60,0.60"/>
    </edge>
    <edge id="N2C" from="N" to="C" priority="2">
        <lane id="N2C_0" index="0" speed="13.89" length="230.40" width="3.20" shape="-6.00,250.00 -6.00,19.60"/>
        <lane id="N2C_1" index="1" speed="13.89" length="230.40" width="3.20" shape="-2.80,250.00 -2.80,19.60"/>
        <lane id="N2C_2" index="2" disallow="all" speed="13.89" length="230.40" width="1.20" shape="-0.60,250.00 -0.60,19.60"/>
    </edge>
    <edge id="S2C" from="S" to="C" priority="2">
        <lane id="S2C_0" index="0" speed="13.89" length="230.40" width="3.20" shape="6.00,-250.00 6.00,-19.60"/>
        <lane id="S2C_1" index="1" speed="13.89" length="230.40" width="3.20" shape="2.80,-250.00 2.80,-19.60"/>
        <lane id="S2C_2" index="2" disallow="all" speed="13.89" length="230.40" width="1.20" shape="0.60,-250.00 0.60,-19.60"/>
    </edge>
    <edge id="W2C" from="W" to="C" priority="1">
        <lane id="W2C_0" index="0" speed="13.89" length="230.40" width="3.20" shape="-250.00,-6.00 -19.60,-6.00"/>
        <lane id="W2C_1" index="1" speed="13.89" length="230.40" width="3.20" shape="-250.00,-2.80 -19.60,-2.80"/>
        <lane id="W2C_2" index="2" disallow="all" speed="13.89" length="230.40" width="1.20" shape="-250.00,-0.60 -19.60,-0.60"/>
    </edge>

    <junction id="C" type="priority" x="0.00" y="0.00" incLanes="N2C_0 N2C_1 N2C_2 E2C_0 E2C_1 E2C_2 S2C_0 S2C_1 S2C_2 W2C_0 W2C_1 W2C_2" intLanes=":C_0_0 :C_1_0 :C_1_1 :C_16_0 :C_4_0 :C_5_0 :C_5_1 :C_7_0 :C_8_0 :C_9_0 :C_9_1 :C_17_0 :C_12_0 :C_13_0 :C_13_1 :C_15_0" shape="-7.60,19.60 7.60,19.60 7.93,15.93 8.93,12.93 10.60,10.60 12.93,8.93 15.93,7.93 19.60,7.60 19.60,-7.60 15.93,-7.93 12.93,-8.93 10.60,-10.60 8.93,-12.93 7.93,-15.93 7.60,-19.60 -7.60,-19.60 -7.93,-15.93 -8.93,-12.93 -10.60,-10.60 -12.93,-8.93 -15.93,-7.93 -19.60,-7.60 -19.60,7.60 -15.93,7.93 -12.93,8.93 -10.60,10.60 -8.93,12.93 -7.93,15.93" radius="12.00">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="E" type="dead_end" x="250.00" y="0.00" incLanes="C2E_0 C2E_1 C2E_2" intLanes="" shape="250.00,1.20 250.00,-7.60 250.00,-1.20"/>
    <junction id="N" type="dead_end" x="0.00" y="250.00" incLanes="C2N_0 C2N_1 C2N_2" intLanes="" shape="-1.20,250.00 7.60,250.00 1.20,250.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-250.00" incLanes="C2S_0 C2S_1 C2S_2" intLanes="" shape="1.20,-250.00 -7.60,-250.00 -1.20,-250.00"/>
    <junction id="W" type="dead_end" x="-250.00" y="0.00" incLanes="C2W_0 C2W_1 C2W_2" intLanes="" shape="-250.00,-1.20 -250.00,7.60 -250.00,1.20"/>

    <junction id=":C_16_0" type="internal" x="0.16" y="6.27" incLanes=":C_3_0 S2C_0 S2C_1" intLanes=":C_5_0 :C_5_1 :C_7_0 :C_8_0 :C_9_0 :C_9_1 :C_13_0 :C_13_1 :C_15_0"/>
    <junction id=":C_17_0" type="internal" x="-0.16" y="-6.27" incLanes=":C_11_0 N2C_0 N2C_1" intLanes=":C_0_0 :C_1_0 :C_1_1 :C_5_0 :C_5_1 :C_7_0 :C_13_0 :C_13_1 :C_15_0"/>

    <connection from="E2C" to="C2N" fromLane="0" toLane="0" via=":C_4_0" dir="r" state="m"/>
    <connection from="E2C" to="C2W" fromLane="0" toLane="0" via=":C_5_0" dir="s" state="m"/>
    <connection from="E2C" to="C2W" fromLane="1" toLane="1" via=":C_5_1" dir="s" state="m"/>
    <connection from="E2C" to="C2S" fromLane="1" toLane="1" via=":C_7_0" dir="l" state="m"/>
    <connection from="N2C" to="C2W" fromLane="0" toLane="0" via=":C_0_0" dir="r" state="M"/>
    <connection from="N2C" to="C2S" fromLane="0" toLane="0" via=":C_1_0" dir="s" state="M"/>
    <connection from="N2C" to="C2S" fromLane="1" toLane="1" via=":C_1_1" dir="s" state="M"/>
    <connection from="N2C" to="C2E" fromLane="1" toLane="1" via=":C_3_0" dir="l" state="m"/>
    <connection from="S2C" to="C2E" fromLane="0" toLane="0" via=":C_8_0" dir="r" state="M"/>
    <connection from="S2C" to="C2N" fromLane="0" toLane="0" via=":C_9_0" dir="s" state="M"/>
    <connection from="S2C" to="C2N" fromLane="1" toLane="1" via=":C_9_1" dir="s" state="M"/>
    <connection from="S2C" to="C2W" fromLane="1" toLane="1" via=":C_11_0" dir="l" state="m"/>
    <connection from="W2C" to="C2S" fromLane="0" toLane="0" via=":C_12_0" dir="r" state="m"/>
    <connection from="W2C" to="C2E" fromLane="0" toLane="0" via=":C_13_0" dir="s" state="m"/>
    <connection from="W2C" to="C2E" fromLane="1" toLane="1" via=":C_13_1" dir="s" state="m"/>
    <connection from="W2C" to="C2N" fromLane="1" toLane="1" via=":C_15_0" dir="l" state="m"/>

    <connection from=":C_0" to="C2W" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_1" to="C2S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_1" to="C2S" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_3" to="C2E" fromLane="0" toLane="1" via=":C_16_0" dir="l" state="m"/>
    <connection from=":C_16" to="C2E" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_4" to="C2N" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_5" to="C2W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_5" to="C2W" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_7" to="C2S" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_8" to="C2E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_9" to="C2N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_9" to="C2N" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_11" to="C2W" fromLane="0" toLane="1" via=":C_17_0" dir="l" state="m"/>
    <connection from=":C_17" to="C2W" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_12" to="C2S" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_13" to="C2E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_13" to="C2E" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_15" to="C2N" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
