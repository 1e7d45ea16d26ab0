"""The one module that wraps Eclipse Zenoh.

Nodes see a :class:`Bus` (one Zenoh session) with publishers, inboxes and
liveliness. The embedded default is a peer session listening on loopback only,
without multicast scouting; distributed runs pass the standard Zenoh flags
(:func:`add_zenoh_arguments`): ``-m/--mode``, ``-e/--connect``, ``-l/--listen``,
``-c/--config``, ``--no-multicast-scouting``.

Callbacks only hand samples to the node loop: a subscriber's callback appends
``(key, payload bytes)`` to an :class:`Inbox` (a thread-safe FIFO) that the node
drains when it is ready. Control traffic is reliable with blocking congestion
control (Zenoh's default drops under load).

``Bus(inline=True)`` (the embedded run: sim and fleet share one session) runs the
subscribers' callbacks in the thread that delivers the sample instead of
zenoh-python's callback thread: a put to a subscriber of the same session then
returns with the sample already in its inbox (no thread hand-over, no wake-up, no
GIL contention between the putting thread and the callback thread). Samples from
other processes (a dashboard, junk on the bus) still go through the callback
thread: each key has a session-local inline subscriber and a remote one.
Liveliness and matching callbacks (rare) always use the callback thread.
Distributed nodes keep the default callback thread (docs/cosim.md, History: taking the
GIL from Zenoh's own thread cost more than the hand-over), but for the one key each
waits on every step (a fleet's ``world``, the sim's ``fleet/*/done``) a distributed
node's loop can block in a Zenoh FIFO channel instead (``subscribe(..., channel=True)``,
:class:`ChannelInbox`): Zenoh's ``recv`` releases the GIL while it blocks, and a sample
wakes the loop's thread directly, without zenoh-python's callback thread taking the
GIL and handing the sample over (``bench/zenoh_handover.py`` measures both). ``recv``
has no timeout in zenoh-python 1.10: a timeout, and any other reason to look again
(a liveliness change, a sample in a callback inbox of the same bus), is a wake-up: a
session-local sample on the channel's key carrying this process's secret attachment,
which the inbox drops (:class:`_Waker` puts it when a timeout is due).
"""

from __future__ import annotations

import logging
import math
import os
import queue
import threading
import time
from collections import deque
from typing import Literal, overload

import zenoh

from cosim.bus import steptrace
from cosim.bus.config import BusConfig
from cosim.errors import BusError

log = logging.getLogger(__name__)


class Inbox:
    """FIFO of ``(key, payload)`` pairs filled by a subscriber callback."""

    def __init__(self, activity: threading.Event | None = None) -> None:
        self._queue: queue.SimpleQueue[tuple[str, bytes]] = queue.SimpleQueue()
        self.activity = activity

    def _push(self, sample: zenoh.Sample) -> None:
        key = str(sample.key_expr)
        if steptrace.enabled:
            steptrace.mark("cb", -1, "/".join(key.rsplit("/", 2)[-2:]))
        self._queue.put((key, sample.payload.to_bytes()))
        if self.activity is not None:
            self.activity.set()

    def get(self, timeout: float | None = None) -> tuple[str, bytes] | None:
        """Next pair, waiting up to ``timeout`` seconds of wall time (None: forever)."""
        try:
            return self._queue.get(timeout=timeout)
        except queue.Empty:
            return None

    def get_nowait(self) -> tuple[str, bytes] | None:
        """Next pair if one is waiting, else None."""
        try:
            return self._queue.get_nowait()
        except queue.Empty:
            return None

    def drain(self) -> list[tuple[str, bytes]]:
        """Every waiting pair, in arrival order."""
        out: list[tuple[str, bytes]] = []
        while True:
            item = self.get_nowait()
            if item is None:
                return out
            out.append(item)

    def pending(self) -> bool:
        """Whether a pair waits."""
        return not self._queue.empty()

    def wait(self, timeout: float | None = None) -> bool:
        """Block until a sample arrived on any inbox of this inbox's bus since the caller
        last cleared its ``activity`` (or ``timeout`` seconds); whether one did."""
        if self.activity is None:
            raise BusError("an inbox without an activity event cannot wait")
        return self.activity.wait(timeout)


CHANNEL_CAPACITY = 1024  # samples a FIFO channel holds before Zenoh's receiving thread waits
WAKE_CHUNK = "_wake"  # key chunk that stands for a wildcard in a channel's wake-up key


class _Waker:
    """One thread per bus that wakes channel inboxes whose wait timed out.

    It sleeps until the earliest armed end; arming a later end than the one it sleeps
    to does not wake it (a lockstep re-arms its deadline every step), disarming never
    does: so it runs about once per timeout, not once per wait.
    """

    def __init__(self) -> None:
        self._cond = threading.Condition()
        self._armed: dict[int, tuple[float, ChannelInbox]] = {}
        self._scheduled = math.inf  # when the thread wakes next (monotonic s)
        self._closed = False
        self._thread: threading.Thread | None = None

    def arm(self, inbox: ChannelInbox, end: float) -> None:
        with self._cond:
            self._armed[id(inbox)] = (end, inbox)
            if self._thread is None:
                self._thread = threading.Thread(target=self._run, name="bus-waker", daemon=True)
                self._thread.start()
            elif end < self._scheduled:
                self._cond.notify()

    def disarm(self, inbox: ChannelInbox) -> None:
        with self._cond:
            self._armed.pop(id(inbox), None)

    def close(self) -> None:
        with self._cond:
            self._closed = True
            self._armed.clear()
            self._cond.notify()

    def _run(self) -> None:
        with self._cond:
            while not self._closed:
                now = time.monotonic()
                for key, (end, inbox) in list(self._armed.items()):
                    if end <= now:
                        del self._armed[key]
                        inbox.wake()
                self._scheduled = min((end for end, _ in self._armed.values()), default=math.inf)
                wait = self._scheduled - now
                self._cond.wait(None if math.isinf(wait) else max(wait, 0.0))
            self._scheduled = math.inf


class ChannelInbox:
    """An :class:`Inbox` on a Zenoh FIFO channel (module docstring): ``get``, ``get_nowait``,
    ``drain`` and ``wait`` as there; :meth:`wake` makes a waiting ``get`` return None and a
    waiting ``wait`` return False, from any thread."""

    def __init__(
        self, session: zenoh.Session, key: str, waker: _Waker, secret: bytes, declared: list
    ) -> None:
        self.key = key
        self._sub = session.declare_subscriber(key, zenoh.handlers.FifoChannel(CHANNEL_CAPACITY))
        declared.append(self._sub)
        wake_key = "/".join(WAKE_CHUNK if c in ("*", "**") else c for c in key.split("/"))
        self._wake_pub = session.declare_publisher(
            wake_key, allowed_destination=zenoh.Locality.SESSION_LOCAL
        )
        declared.append(self._wake_pub)
        self._waker, self._secret = waker, secret
        self._pending: deque[tuple[str, bytes]] = deque()

    def wake(self) -> None:
        """Make the thread waiting on this inbox look again."""
        try:
            self._wake_pub.put(b"", attachment=self._secret)
        except Exception as exc:  # the session closing under a late wake-up
            log.debug("wake-up not sent: %s", exc)

    def _take(self, sample: zenoh.Sample) -> bool:
        """Keep ``sample`` unless it is one of this process's wake-ups; whether kept."""
        att = sample.attachment
        if att is not None and att.to_bytes() == self._secret and not sample.payload:
            return False
        key = str(sample.key_expr)
        if steptrace.enabled:
            steptrace.mark("cb", -1, "/".join(key.rsplit("/", 2)[-2:]))
        self._pending.append((key, sample.payload.to_bytes()))
        return True

    def _poll(self) -> bool:
        """Move what the channel holds to the pending pairs; whether any is pending."""
        while (sample := self._sub.try_recv()) is not None:
            self._take(sample)
        return bool(self._pending)

    def wait(self, timeout: float | None = None) -> bool:
        """Block until a sample is pending (True), a wake-up or ``timeout`` seconds (False)."""
        if self._pending or self._poll():
            return True
        if timeout is not None:
            if timeout <= 0:
                return False
            self._waker.arm(self, time.monotonic() + timeout)
        try:
            sample = self._sub.recv()  # the GIL is released while it blocks
        finally:
            if timeout is not None:
                self._waker.disarm(self)
        return self._take(sample) or self._poll()

    def pending(self) -> bool:
        """Whether a pair waits."""
        return bool(self._pending) or self._poll()

    def get(self, timeout: float | None = None) -> tuple[str, bytes] | None:
        """Next pair, waiting up to ``timeout`` seconds (None: until a sample or a wake-up)."""
        deadline = None if timeout is None else time.monotonic() + timeout
        while not self._pending:
            left = None if deadline is None else deadline - time.monotonic()
            if not self.wait(left):
                return None
        return self._pending.popleft()

    def get_nowait(self) -> tuple[str, bytes] | None:
        """Next pair if one is waiting, else None."""
        if self._pending or self._poll():
            return self._pending.popleft()
        return None

    def drain(self) -> list[tuple[str, bytes]]:
        """Every waiting pair, in arrival order."""
        self._poll()
        out = list(self._pending)
        self._pending.clear()
        return out


class _Activity(threading.Event):
    """The bus's "anything new" event; setting it also wakes the channel inboxes."""

    def __init__(self) -> None:
        super().__init__()
        self.channels: list[ChannelInbox] = []

    def set(self) -> None:
        super().set()
        for inbox in self.channels:
            inbox.wake()


class LivelinessInbox(Inbox):
    """FIFO of ``(key, alive)`` liveliness events (``alive`` False when a token is gone)."""

    def _push(self, sample: zenoh.Sample) -> None:  # type: ignore[override]
        self._queue.put((str(sample.key_expr), sample.kind == zenoh.SampleKind.PUT))  # type: ignore[arg-type]
        if self.activity is not None:
            self.activity.set()


class Publisher:
    """A declared publisher (reliable, blocking congestion control)."""

    def __init__(self, session: zenoh.Session, key: str) -> None:
        self.key = key
        self._pub = session.declare_publisher(
            key,
            congestion_control=zenoh.CongestionControl.BLOCK,
            reliability=zenoh.Reliability.RELIABLE,
        )

    def put(self, payload: bytes) -> None:
        """Publish ``payload``."""
        self._pub.put(payload)

    @property
    def matched(self) -> bool:
        """Whether any subscriber (in this process or on the network) matches the key."""
        # zenoh's stub says bool; at run time it is a MatchingStatus
        return bool(self._pub.matching_status.matching)  # type: ignore[attr-defined]

    def undeclare(self) -> None:
        """Drop the publisher."""
        self._pub.undeclare()


class Interest:
    """Whether any subscriber matches a key expression (wildcards allowed), e.g. whether
    anyone listens to some vehicle's state.

    Kept up to date by a matching listener (one notification per change), so
    :attr:`any` is a plain read in a loop, where polling every publisher's matching
    status each step would not be. Nothing is ever published on the key.
    """

    def __init__(self, session: zenoh.Session, key: str) -> None:
        self.key = key
        self._pub = session.declare_publisher(key)
        self.any = False
        self._listener = self._pub.declare_matching_listener(self._on_matching)
        # read after the listener exists: a change from here on is notified
        self.any = bool(self._pub.matching_status.matching)  # type: ignore[attr-defined]

    def _on_matching(self, status: zenoh.MatchingStatus) -> None:
        self.any = bool(status.matching)

    def undeclare(self) -> None:
        """Drop the listener."""
        self._listener.undeclare()
        self._pub.undeclare()


class Bus:
    """One Zenoh session of one node process; use as a context manager.

    Parameters
    ----------
    config : BusConfig
    inline : bool
        Run subscriber callbacks in the delivering thread (see the
        module docstring): for a session whose nodes talk to each other in-process.
    """

    def __init__(self, config: BusConfig | None = None, inline: bool = False) -> None:
        self.config = config or BusConfig()
        self.inline = inline
        self._session: zenoh.Session | None = None
        self._declared: list = []
        self._publishers: dict[str, Publisher] = {}
        # set by every inbox of this session when a sample arrives: lets one thread
        # wait for "anything new" across several inboxes without spinning
        self.activity = _Activity()
        self._waker = _Waker()
        self._secret = os.urandom(16)  # marks this process's own wake-up samples

    def __enter__(self) -> Bus:
        self.open()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def open(self) -> None:
        """Open the session (raises BusError with Zenoh's reason)."""
        conf = self.config.to_zenoh()
        try:
            self._session = zenoh.open(conf)
        except Exception as exc:
            raise BusError(f"cannot open a Zenoh session ({self.config}): {exc}") from None

    @property
    def session(self) -> zenoh.Session:
        if self._session is None:
            raise BusError("the bus is not open")
        return self._session

    @property
    def zid(self) -> str:
        """This session's Zenoh id."""
        return str(self.session.zid())

    def close(self) -> None:
        """Undeclare everything and close the session."""
        if self._session is None:
            return
        for entity in reversed(self._declared):
            try:
                entity.undeclare()
            except Exception as exc:  # closing must not raise over the caller's error
                log.debug("undeclare failed: %s", exc)
        self._declared.clear()
        self._publishers.clear()
        self._waker.close()
        self.activity.channels.clear()
        self._session.close()
        self._session = None

    def publisher(self, key: str) -> Publisher:
        """The publisher of ``key`` (declared once, reused)."""
        pub = self._publishers.get(key)
        if pub is None:
            pub = self._publishers[key] = Publisher(self.session, key)
            self._declared.append(pub)
        return pub

    def drop_publisher(self, key: str) -> None:
        """Undeclare the publisher of ``key`` if there is one."""
        pub = self._publishers.pop(key, None)
        if pub is not None:
            self._declared.remove(pub)
            pub.undeclare()

    def put(self, key: str, payload: bytes) -> None:
        """Publish ``payload`` on ``key`` through its declared publisher."""
        self.publisher(key).put(payload)

    @overload
    def subscribe(
        self, key: str, inbox: Inbox | None = None, channel: Literal[False] = False
    ) -> Inbox: ...

    @overload
    def subscribe(
        self, key: str, inbox: None = None, channel: bool = True
    ) -> Inbox | ChannelInbox: ...

    def subscribe(
        self, key: str, inbox: Inbox | None = None, channel: bool = False
    ) -> Inbox | ChannelInbox:
        """Subscribe to ``key`` (may contain wildcards); samples go to ``inbox``.

        ``channel``: a :class:`ChannelInbox` of its own (not on an inline bus, whose
        session-local samples are handed over inline already): other inboxes' samples
        and liveliness changes of this bus wake a thread waiting on it."""
        if channel and not self.inline:
            if inbox is not None:
                raise BusError(f"subscribe({key!r}): a channel inbox is not shared")
            chan = ChannelInbox(self.session, key, self._waker, self._secret, self._declared)
            self.activity.channels.append(chan)
            return chan
        inbox = inbox or Inbox(self.activity)
        if self.inline:  # this session's samples inline, other processes' through the thread
            for origin, indirect in (
                (zenoh.Locality.SESSION_LOCAL, False),
                (zenoh.Locality.REMOTE, True),
            ):
                sub = self.session.declare_subscriber(
                    key,
                    zenoh.handlers.Callback(inbox._push, indirect=indirect),
                    allowed_origin=origin,
                )
                self._declared.append(sub)
        else:
            self._declared.append(self.session.declare_subscriber(key, inbox._push))
        return inbox

    def interest(self, key: str) -> Interest:
        """Whether anyone subscribes to something matching ``key`` (see :class:`Interest`)."""
        interest = Interest(self.session, key)
        self._declared.append(interest)
        return interest

    def token(self, key: str) -> zenoh.LivelinessToken:
        """Declare a liveliness token on ``key`` (gone when the session closes or dies)."""
        tok = self.session.liveliness().declare_token(key)
        self._declared.append(tok)
        return tok

    def watch_liveliness(self, key: str) -> LivelinessInbox:
        """Liveliness events on ``key`` (with history: tokens alive now are reported)."""
        inbox = LivelinessInbox(self.activity)
        sub = self.session.liveliness().declare_subscriber(key, inbox._push, history=True)
        self._declared.append(sub)
        return inbox

    def serve(self, key: str, payload: bytes) -> None:
        """Answer every query on ``key`` with ``payload`` (a fixed document, e.g. the config)."""

        def reply(query: zenoh.Query) -> None:
            query.reply(key, payload)

        q = self.session.declare_queryable(key, reply)
        self._declared.append(q)

    def fetch(self, key: str, timeout: float = 2.0) -> bytes | None:
        """The first reply to a query on ``key`` within ``timeout`` seconds, or None."""
        for reply in self.session.get(key, timeout=timeout):
            if reply.ok is not None:
                return reply.ok.payload.to_bytes()
        return None

    def alive(self, key: str, timeout: float = 1.0) -> list[str]:
        """Keys of the liveliness tokens alive now under ``key``."""
        replies = self.session.liveliness().get(key, timeout=timeout)
        out = []
        for reply in replies:
            if reply.ok is not None:
                out.append(str(reply.ok.key_expr))
        return out
