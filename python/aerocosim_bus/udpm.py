"""LCM's UDP multicast transport (udpm://) in pure Python: the datagrams liblcm 1.3 sends.

Debian has no LCM Python bindings, so this speaks the wire itself, as the C++ runtime's
transport does (docs/messages.md, "The wire"):

- a message whose channel, terminator and payload fit in 65,499 bytes goes in one datagram:
  ``"LC02"`` (big-endian magic), a sender sequence number (uint32), the channel name and a NUL,
  the encoded message;
- a longer one in ``"LC03"`` fragments: magic, sequence number, the message's size and this
  fragment's offset (uint32 each), the fragment's number and count (uint16 each), then (the
  first fragment only) the channel and its NUL, then at most 65,487 bytes of the message.

Whatever arrives that is none of these (too short, unterminated, a bad fragment) is counted in
``malformed`` and dropped: a participant never dies of what it hears.
"""

import re
import select
import socket
import struct

SHORT_MAGIC = 0x4C433032  # "LC02"
LONG_MAGIC = 0x4C433033  # "LC03"
SHORT_MESSAGE_MAX = 65499  # channel + NUL + payload in one datagram (liblcm 1.3 on Linux)
FRAGMENT_PAYLOAD = 65487  # bytes after a fragment's 20-byte header
CHANNEL_MAX = 63  # LCM_MAX_CHANNEL_NAME_LENGTH
LONG_MESSAGE_MAX = 16 * 1024 * 1024  # liblcm's bound on a reassembled message
DEFAULT_GROUP, DEFAULT_PORT = "239.255.76.67", 7667


class UdpmUrlError(ValueError):
    """A udpm URL that cannot be used; the message names the part and what is accepted."""


def parse_udpm_url(url):
    """``udpm://GROUP:PORT?ttl=N&recv_buf_size=B`` -> (group, port, ttl, recv_buf_size).

    Defaults as liblcm's: 239.255.76.67:7667, ttl 0, the kernel's buffer (0)."""
    if not url.startswith("udpm://"):
        raise UdpmUrlError("'%s' is not a udpm:// URL" % url)
    network, _, query = url[len("udpm://"):].partition("?")
    group, port = DEFAULT_GROUP, DEFAULT_PORT
    if network:
        group, colon, port_text = network.partition(":")
        if colon:
            if not re.fullmatch(r"[0-9]{1,5}", port_text) or not 1 <= int(port_text) <= 65535:
                raise UdpmUrlError("in LCM URL '%s': the port '%s' is not a number from 1 to 65535" % (url, port_text))
            port = int(port_text)
    try:
        first_octet = socket.inet_aton(group)[0]
    except OSError:
        first_octet = 0
    if first_octet >> 4 != 0xE:
        raise UdpmUrlError("in LCM URL '%s': '%s' is not a multicast IPv4 address (224.0.0.0 to 239.255.255.255)" %
                           (url, group))
    ttl, recv_buf_size = 0, 0
    for option in filter(None, query.split("&")):
        key, _, value = option.partition("=")
        if key == "ttl":
            if not re.fullmatch(r"[0-9]{1,3}", value) or int(value) > 255:
                raise UdpmUrlError("in LCM URL '%s': ttl '%s' is not a number from 0 to 255" % (url, value))
            ttl = int(value)
        elif key == "recv_buf_size":
            if not re.fullmatch(r"[0-9]{1,10}", value) or int(value) > 1 << 30:
                raise UdpmUrlError("in LCM URL '%s': recv_buf_size '%s' is not a number of bytes from 0 to 1073741824" %
                                   (url, value))
            recv_buf_size = int(value)
        else:
            raise UdpmUrlError("in LCM URL '%s': unknown option '%s' (a udpm URL takes ttl and recv_buf_size)" %
                               (url, key))
    return group, port, ttl, recv_buf_size


def short_datagram(seqno, channel, data):
    """The LC02 datagram of one message (channel and payload fit in one)."""
    return struct.pack(">II", SHORT_MAGIC, seqno & 0xFFFFFFFF) + channel.encode() + b"\0" + bytes(data)


def fragment_datagrams(seqno, channel, data):
    """The LC03 fragments of a message too long for one datagram, in order."""
    data = bytes(data)
    name = channel.encode() + b"\0"
    count = (len(name) + len(data) + FRAGMENT_PAYLOAD - 1) // FRAGMENT_PAYLOAD
    if count > 65535 or len(data) > LONG_MESSAGE_MAX:
        raise ValueError("a %d-byte message on %s is longer than LCM sends (16 MB)" % (len(data), channel))
    out, offset = [], 0
    for number in range(count):
        room = FRAGMENT_PAYLOAD - (len(name) if number == 0 else 0)
        piece = data[offset:offset + room]
        header = struct.pack(">IIIIHH", LONG_MAGIC, seqno & 0xFFFFFFFF, len(data), offset, number, count)
        out.append(header + (name if number == 0 else b"") + piece)
        offset += len(piece)
    return out


class Reassembly:
    """Fragments of LC03 messages, one message in flight per sender (as liblcm)."""

    def __init__(self):
        self._slots = {}  # sender address -> [seqno, channel, bytearray, fragments left]

    def add(self, datagram, sender):
        """A fragment: the (channel, bytes) it completes, None while incomplete, or raises
        ValueError when it is malformed."""
        if len(datagram) < 20:
            raise ValueError("a fragment shorter than its header")
        _, seqno, size, offset, number, count = struct.unpack_from(">IIIIHH", datagram)
        body = datagram[20:]
        if count == 0 or number >= count or size > LONG_MESSAGE_MAX:
            raise ValueError("a fragment numbered %d of %d, of a %d-byte message" % (number, count, size))
        slot = self._slots.get(sender)
        if number == 0:
            end = body.find(b"\0", 0, CHANNEL_MAX + 1)
            if end < 0:
                raise ValueError("a first fragment whose channel is unterminated or longer than 63 bytes")
            channel = body[:end].decode("utf-8", "replace")
            body = body[end + 1:]
            slot = [seqno, channel, bytearray(size), count]
            self._slots[sender] = slot  # a message in flight from this sender is given up
        elif slot is None or slot[0] != seqno:
            return None  # its first fragment was lost: so is the message
        if offset > size or len(body) > size - offset:
            del self._slots[sender]
            raise ValueError("a fragment past the end of its message")
        slot[2][offset:offset + len(body)] = body
        slot[3] -= 1
        if slot[3] > 0:
            return None
        del self._slots[sender]
        return slot[1], bytes(slot[2])


class UdpmBus:
    """One socket on an LCM udpm URL: publish messages, receive those of every channel.

    ``receive(timeout_s)`` returns the (channel, bytes) that arrived, waiting at most
    ``timeout_s`` for the first; ``fileno()`` for a caller's own select."""

    def __init__(self, url):
        group, port, ttl, recv_buf_size = parse_udpm_url(url)
        self.url = url
        self.malformed = 0
        self._seqno = 0
        self._reassembly = Reassembly()
        self._destination = (group, port)
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            # Several processes of the host share the group's port, as with liblcm.
            s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            if recv_buf_size > 0:  # as root beyond net.core.rmem_max (a full buffer loses datagrams)
                try:
                    s.setsockopt(socket.SOL_SOCKET, getattr(socket, "SO_RCVBUFFORCE", 33), recv_buf_size)
                except OSError:
                    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, recv_buf_size)
            s.bind(("", port))
            if hasattr(socket, "IP_MULTICAST_ALL"):  # only our group, not every one the host joined on the port
                s.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_ALL, 0)
            membership = struct.pack("4s4s", socket.inet_aton(group), socket.inet_aton("0.0.0.0"))
            try:
                s.setsockopt(socket.IPPROTO_IP, socket.IP_ADD_MEMBERSHIP, membership)
            except OSError as e:
                raise OSError("%s: cannot join the multicast group %s (no multicast route? run with --netns as root): %s" %
                              (url, group, e)) from e
            s.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, ttl)
            s.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_LOOP, 1)
        except BaseException:
            s.close()
            raise
        s.setblocking(False)
        self._socket = s

    def fileno(self):
        return self._socket.fileno()

    def close(self):
        self._socket.close()

    def publish(self, channel, data):
        """Sends one message on `channel` (one datagram, or fragments if it is long)."""
        if len(channel.encode()) > CHANNEL_MAX:
            raise ValueError("channel name '%s' is longer than LCM's 63 bytes" % channel)
        seqno = self._seqno
        self._seqno = (self._seqno + 1) & 0xFFFFFFFF
        if len(channel.encode()) + 1 + len(data) <= SHORT_MESSAGE_MAX:
            datagrams = [short_datagram(seqno, channel, data)]
        else:
            datagrams = fragment_datagrams(seqno, channel, data)
        for d in datagrams:
            while True:
                try:
                    self._socket.sendto(d, self._destination)
                    break
                except BlockingIOError:  # the send buffer is full for a moment
                    select.select([], [self._socket], [], 0.01)

    def receive(self, timeout_s):
        """The messages that arrived, as (channel, bytes), after waiting at most `timeout_s`
        for the first datagram (0: only what is already here)."""
        messages = []
        if timeout_s > 0:
            ready, _, _ = select.select([self._socket], [], [], timeout_s)
            if not ready:
                return messages
        while True:
            try:
                datagram, sender = self._socket.recvfrom(65536)
            except (BlockingIOError, InterruptedError):
                return messages
            message = self._decode(datagram, sender)
            if message is not None:
                messages.append(message)

    def _decode(self, datagram, sender):
        if len(datagram) < 8:
            self.malformed += 1
            return None
        magic = struct.unpack_from(">I", datagram)[0]
        if magic == LONG_MAGIC:
            try:
                return self._reassembly.add(datagram, sender)
            except ValueError:
                self.malformed += 1
                return None
        if magic != SHORT_MAGIC:
            self.malformed += 1
            return None
        end = datagram.find(b"\0", 8, 8 + CHANNEL_MAX + 1)
        if end < 0:
            self.malformed += 1
            return None
        return datagram[8:end].decode("utf-8", "replace"), datagram[end + 1:]

