<?xml version="1.0" encoding="UTF-8"?>
<!-- Two lanes per direction, 13.89 m/s (50 km/h), 3.2 m lanes: index 0 outer (right),
     index 1 inner. Index 2 is a 1.2 m median strip next to the centre line that no vehicle
     class may use (disallow="all", no connections): the inner lanes of the two directions
     are 2 x (1.2 + 3.2 / 2) = 5.6 m apart centre to centre, more than the 5 m spacing spec
     between any two vehicles (without the strip they would be 3.2 m apart).
     North-south is the major road (priority 2), east-west the minor (priority 1):
     SUMO-driven vehicles follow SUMO's priority rules at C (minor yields to major). -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="N2C" from="N" to="C" priority="2" numLanes="3" speed="13.89" width="3.2">
        <lane index="2" width="1.2" disallow="all"/>
    </edge>
    <edge id="S2C" from="S" to="C" priority="2" numLanes="3" speed="13.89" width="3.2">
        <lane index="2" width="1.2" disallow="all"/>
    </edge>
    <edge id="E2C" from="E" to="C" priority="1" numLanes="3" speed="13.89" width="3.2">
        <lane index="2" width="1.2" disallow="all"/>
    </edge>
    <edge id="W2C" from="W" to="C" priority="1" numLanes="3" speed="13.89" width="3.2">
        <lane index="2" width="1.2" disallow="all"/>
    </edge>
    <edge id="C2N" from="C" to="N" priority="2" numLanes="3" speed="13.89" width="3.2">
        <lane index="2" width="1.2" disallow="all"/>
    </edge>
    <edge id="C2S" from="C" to="S" priority="2" numLanes="3" speed="13.89" width="3.2">
        <lane index="2" width="1.2" disallow="all"/>
    </edge>
    <edge id="C2E" from="C" to="E" priority="1" numLanes="3" speed="13.89" width="3.2">
        <lane index="2" width="1.2" disallow="all"/>
    </edge>
    <edge id="C2W" from="C" to="W" priority="1" numLanes="3" speed="13.89" width="3.2">
        <lane index="2" width="1.2" disallow="all"/>
    </edge>
</edges>
