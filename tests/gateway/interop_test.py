#!/usr/bin/env python3
"""Tests rcll-gateway against an outside client that shares no code with rcll-bench: this file
speaks the 2019 refbox protocol as written in shared/spec/refbox-protocol-2019.md (V2 framing with
struct, AES-128-CBC team peers with python3-cryptography, protobuf text <-> binary through
`protoc --encode/--decode` over the .proto files the build writes). It plays a realtime game as
the referee (TCP) and as an external team (public and encrypted cyan peer): team name, phases,
beacons (and the refbox's beacon warnings), a machine report in EXPLORATION, a prepare in PRODUCTION, bad frames on every channel,
POST_GAME; then checks the game's report.json.

Usage: interop_test.py RCLL_BENCH PROTO_DIR SOURCE_DIR   (ctest: GatewayInterop.IndependentClient)
Sockets: loopback only (127.0.0.1, and [::1] for the dual-stack check); the game runs --inproc
(memq bus), so no multicast is used."""
import glob, hashlib, json, os, re, select, shutil, socket, struct, subprocess, sys, tempfile, time

try:
    from cryptography.hazmat.primitives.ciphers import Cipher, algorithms, modes
    from cryptography.hazmat.primitives import padding
except ImportError:
    sys.exit("interop_test: python3-cryptography is missing (scripts/setup installs it)")

if len(sys.argv) != 4:
    sys.exit(__doc__)
BENCH, PROTO_DIR, SOURCE_DIR = sys.argv[1:4]
if not shutil.which("protoc"):
    sys.exit("interop_test: protoc is missing (scripts/setup installs protobuf-compiler)")
HOST = "127.0.0.1"
BASE = 20000 + (os.getpid() * 7 % 1000) * 10  # below the ephemeral ports (32768-); TCP BASE, public BASE+1/+2, cyan +3/+4, magenta +5/+6

# message name -> (file, msg_type); msg_type -> name
TYPES, BY_TYPE = {}, {}
for f in sorted(glob.glob(os.path.join(PROTO_DIR, "*.proto"))):
    text = open(f).read()
    for m in re.finditer(r"message\s+(\w+)\s*\{\s*enum\s+CompType\s*\{\s*COMP_ID\s*=\s*(\d+);\s*MSG_TYPE\s*=\s*(\d+);", text):
        TYPES[m.group(1)] = (os.path.basename(f), int(m.group(3)))
        BY_TYPE[(int(m.group(2)), int(m.group(3)))] = m.group(1)


def encode(name, txt):
    f, _ = TYPES[name]
    r = subprocess.run(["protoc", "-I", PROTO_DIR, "--encode=llsf_msgs." + name, f], input=txt.encode(),
                       capture_output=True, check=True)
    return r.stdout


def decode(name, data):
    f, _ = TYPES[name]
    r = subprocess.run(["protoc", "-I", PROTO_DIR, "--decode=llsf_msgs." + name, f], input=data,
                       capture_output=True)
    if r.returncode != 0:
        raise RuntimeError("protoc cannot decode %s: %s" % (name, r.stderr.decode()))
    return r.stdout.decode()


def derive_key(s, n=16):
    d = hashlib.sha256(s.encode()).digest()
    for _ in range(7):
        d = hashlib.sha256(d).digest()
    return d[:n]


assert derive_key("randomkey").hex() == "16cf20322cb9067a2b072bfe210e6fb9"


def frame(name, txt, key=None):
    body = encode(name, txt)
    inner = struct.pack(">HH", 2000, TYPES[name][1]) + body
    if key is None:
        return struct.pack(">BBBBI", 2, 0, 0, 0, len(inner)) + inner
    iv = os.urandom(16)
    p = padding.PKCS7(128).padder()
    pt = p.update(inner) + p.finalize()
    e = Cipher(algorithms.AES(key), modes.CBC(iv)).encryptor()
    ct = e.update(pt) + e.finalize()
    return struct.pack(">BBBBI", 2, 2, 0, 0, len(iv) + len(ct)) + iv + ct


def unframe_dgram(d, key=None):
    ver, cipher, r2, r3, size = struct.unpack(">BBBBI", d[:8])
    assert ver == 2, "header version %d" % ver
    assert r2 == 0 and r3 == 0
    assert len(d) == 8 + size, "payload_size %d, datagram %d" % (size, len(d))
    assert len(d) <= 1024, "datagram of %d bytes" % len(d)
    pl = d[8:]
    if cipher == 0:
        assert key is None, "plain datagram on an encrypted peer"
    else:
        assert key is not None, "encrypted datagram (cipher %d) on a plain peer" % cipher
        assert cipher == 2, "cipher %d" % cipher
        dec = Cipher(algorithms.AES(key), modes.CBC(pl[:16])).decryptor()
        pt = dec.update(pl[16:]) + dec.finalize()
        u = padding.PKCS7(128).unpadder()
        pl = u.update(pt) + u.finalize()
    comp, mt = struct.unpack(">HH", pl[:4])
    name = BY_TYPE.get((comp, mt))
    assert name, "unknown (comp %d, type %d)" % (comp, mt)
    return name, decode(name, pl[4:])


def arrivals(sock, timeout, recv):
    """What recv(sock) returns each time sock is readable, for timeout seconds."""
    end = time.time() + timeout
    while time.time() < end:
        r, _, _ = select.select([sock], [], [], max(0, end - time.time()))
        if not r:
            return
        yield recv(sock)


def has_ipv6_loopback():
    try:
        with socket.socket(socket.AF_INET6, socket.SOCK_STREAM) as t:
            t.bind(("::1", 0))
        return True
    except OSError:
        return False


class Tcp:
    def __init__(self, port=BASE, host=HOST):
        self.s = socket.create_connection((host, port), timeout=5)
        self.buf = b""
        self.closed = False
        self.attention = []  # every AttentionMessage text seen

    def send(self, name, txt):
        self.s.sendall(frame(name, txt))

    def read(self, timeout):
        """All complete frames that arrive within timeout seconds: [(name, text)]."""
        out = []
        for chunk in arrivals(self.s, timeout, lambda s: s.recv(65536)):
            if not chunk:
                self.closed = True
                break
            self.buf += chunk
            while len(self.buf) >= 8:
                ver, cipher, _, _, size = struct.unpack(">BBBBI", self.buf[:8])
                assert ver == 2 and cipher == 0, "TCP frame header %r" % self.buf[:8]
                if len(self.buf) < 8 + size:
                    break
                pl, self.buf = self.buf[8:8 + size], self.buf[8 + size:]
                comp, mt = struct.unpack(">HH", pl[:4])
                name = BY_TYPE.get((comp, mt))
                assert name, "unknown (comp %d, type %d) on TCP" % (comp, mt)
                out.append((name, decode(name, pl[4:])))
                if name == "AttentionMessage":
                    self.attention.append(out[-1][1])
        return out


class Peer:
    def __init__(self, bind_port, send_port, key=None):
        self.s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.s.bind((HOST, bind_port))
        self.send_port, self.key = send_port, key

    def send(self, name, txt):
        d = frame(name, txt, self.key)
        assert len(d) <= 1024
        self.s.sendto(d, (HOST, self.send_port))

    def read(self, timeout):
        return [unframe_dgram(d, self.key) for d in arrivals(self.s, timeout, lambda s: s.recvfrom(65536)[0])]


def names(msgs):
    return [n for n, _ in msgs]


def first(msgs, name):
    for n, t in msgs:
        if n == name:
            return t
    return None


def check(cond, what):
    print(("ok    " if cond else "FAIL  ") + what, flush=True)
    if not cond:
        check.failed += 1


check.failed = 0


SCENARIO = """name: interop
seed: 1
bus: {tick_ms: 200, dead_timeout_s: 10}
game: {setup_s: 0, exploration_s: 60, production_s: 1020, overtime_s: 0}
teams:
  cyan: {name: Carologistics, external: true}
  magenta: {name: "", robots: 0}
field: {layout: %(src)s/field-layouts/default.yaml}
gateway:
  bind: host-loopback
  referee: external
  realtime: true
  post_game_s: 3
  server_port: %(b0)d
  public_peer: {send_port: %(b1)d, recv_port: %(b2)d}
  cyan_peer: {send_port: %(b3)d, recv_port: %(b4)d}
  magenta_peer: {send_port: %(b5)d, recv_port: %(b6)d}
  crypto_keys: {Carologistics: randomkey}
"""


def play(tcp):
    """The referee and the external team; returns when the referee has ended the game."""
    key = derive_key("randomkey")
    hello = tcp.read(1.5)
    check(names(hello)[:3] == ["VersionInfo", "GameInfo", "GameState"],
          "TCP speaks first: VersionInfo, GameInfo, GameState (got %s)" % names(hello)[:3])
    v = first(hello, "VersionInfo") or ""
    check("version_major: 2019" in v, "VersionInfo 2019 (%s)" % v.replace("\n", " ").strip())
    check("PRE_GAME" in (first(hello, "GameState") or ""), "PRE_GAME until the referee acts")
    check('"Carologistics"' in (first(hello, "GameInfo") or ""), "GameInfo knows Carologistics")
    if has_ipv6_loopback():  # the 2019 refbox listens dual-stack: "localhost" may resolve to ::1 first
        v6 = Tcp(BASE, "::1")
        check(names(v6.read(1.5))[:3] == ["VersionInfo", "GameInfo", "GameState"], "TCP on [::1] greets as on 127.0.0.1")
        v6.s.close()
    else:
        print("note  this machine has no IPv6 loopback: [::1] not checked")

    pub = Peer(BASE + 1, BASE + 2)
    cyan = Peer(BASE + 3, BASE + 4)  # plain until the public GameState names the team
    tcp.send("SetTeamName", 'team_name: "Carologistics" team_color: CYAN')
    tcp.send("SetGamePhase", "phase: EXPLORATION")
    tcp.send("SetGameState", "state: RUNNING")
    got = pub.read(2.5)
    gss = [t for n, t in got if n == "GameState"]
    check(any('team_cyan: "Carologistics"' in t for t in gss), "public GameState names cyan Carologistics")
    check(any("EXPLORATION" in t and "RUNNING" in t for t in gss), "public GameState: EXPLORATION RUNNING")
    check("BeaconSignal" in names(got), "the refbox's beacon on the public peer")
    cyan.key = key  # the team switches to its key, as the 2019 tools do
    seq = [0]

    def beacons():
        now = time.time()
        for n in (1, 2, 3):
            seq[0] += 1
            cyan.send("BeaconSignal",
                      'time { sec: %d nsec: %d } seq: %d number: %d team_name: "Carologistics" '
                      'peer_name: "R-%d" team_color: CYAN pose { timestamp { sec: %d nsec: 0 } x: %d y: 0.5 ori: 0 }'
                      % (int(now), int((now % 1) * 1e9), seq[0], n, n, int(now), n))

    for _ in range(3):
        beacons()
        time.sleep(0.5)
    # the refbox's beacon warnings: a robot clock 10 s ahead, a beacon without colour, another refbox
    cyan.send("BeaconSignal", 'time { sec: %d nsec: 0 } seq: 1 number: 3 team_name: "Carologistics" '
              'peer_name: "R-3" team_color: CYAN' % (int(time.time()) + 10))
    cyan.send("BeaconSignal", 'time { sec: %d nsec: 0 } seq: 1 number: 2 team_name: "Carologistics" '
              'peer_name: "R-2\\377"' % int(time.time()))  # and a byte that is not UTF-8
    cyan.send("MachineReport", 'team_color: CYAN machines { name: "C-\\377\\n" zone: C_Z12 }')
    pub.send("BeaconSignal", 'time { sec: %d nsec: 0 } seq: 1 number: 0 team_name: "LLSF" peer_name: "RefBox"'
             % int(time.time()))
    cyan.send("MachineReport", 'team_color: CYAN machines { name: "C-BS" zone: C_Z11 rotation: 90 }')
    t_end, team = time.time() + 3, []
    while time.time() < t_end:
        beacons()
        team += cyan.read(1.0)
    mri = [t for n, t in team if n == "MachineReportInfo"]
    check(len(mri) > 0, "encrypted MachineReportInfo on the cyan peer (%d)" % len(mri))
    check(any('"C-BS"' in t for t in mri), "MachineReportInfo lists the reported C-BS")
    robots = [t for n, t in tcp.read(1.0) if n == "RobotInfo"]
    att = " | ".join(tcp.attention).replace("\n", " ")
    m = re.search(r"R-3 of Carologistics has a clock offset of ([0-9.]+) s", att)
    check(m is not None and 8.5 < float(m.group(1)) < 10.5, "attention: R-3's clock about 10 s ahead (%s)"
          % (m.group(1) if m else None))
    check("R-2? of Carologistics sends beacons without team colour" in att,
          "attention: R-2's beacon without colour, its bad byte shown as '?'")
    check("Another refbox" in att, "attention: another refbox's beacon")
    check(att.count("clock offset") == 1, "the clock warning once, not per beacon (%d)" % att.count("clock offset"))
    check(any(t.count("number:") >= 3 and "Carologistics" in t for t in robots), "RobotInfo over TCP has our 3 robots")

    tcp.send("SetGamePhase", "phase: PRODUCTION")
    time.sleep(1.0)
    beacons()
    cyan.send("PrepareMachine", 'team_color: CYAN machine: "C-BS" instruction_bs { side: INPUT color: BASE_RED }')
    tcp.send("PrepareMachine", 'team_color: CYAN machine: "C-CS1" instruction_cs { operation: RETRIEVE_CAP }')
    t_end, team, bs, cs = time.time() + 4, [], set(), set()
    while time.time() < t_end:
        beacons()
        for n, t in cyan.read(1.0):
            team.append((n, t))
            if n == "MachineInfo":
                for name, seen in (("C-BS", bs), ("C-CS1", cs)):
                    m = re.search(r'name: "%s".*?state: "([A-Z-]*)"' % name, t, re.S)
                    if m:
                        seen.add(m.group(1))
    check("MachineInfo" in names(team), "MachineInfo on the cyan peer in PRODUCTION")
    check(bool(bs & {"PREPARED", "PROCESSING", "PROCESSED", "READY-AT-OUTPUT"}),
          "C-BS leaves IDLE after our PrepareMachine on the team peer (seen %s)" % sorted(bs))
    check(cs == {"IDLE"}, "C-CS1 stays IDLE: a prepare over TCP is not taken (seen %s)" % sorted(cs))
    check("RingInfo" in names(team), "RingInfo on the cyan peer")
    check("OrderInfo" in names(pub.read(2.5)), "OrderInfo on the public peer")

    # bad input on every channel: the connection and the game go on
    tcp.s.sendall(struct.pack(">BBBBI", 2, 0, 0, 0, 6) + struct.pack(">HH", 2000, 9999) + b"\x08\x01")
    tcp.s.sendall(struct.pack(">BBBBI", 2, 0, 0, 0, 6) + struct.pack(">HH", 2000, 22) + b"\xff\xff")
    cyan.s.sendto(b"\x02\x00\x00\x00\x00\x00\x00\x05hello", (HOST, BASE + 4))
    pub.s.sendto(b"\x07" + os.urandom(999), (HOST, BASE + 2))
    check("GameState" in names(tcp.read(1.5)), "TCP still served after bad frames")

    tcp.send("SetGamePhase", "phase: POST_GAME")
    end = tcp.read(2.0)
    check(any("POST_GAME" in t for n, t in end if n == "GameState"), "GameState POST_GAME over TCP after the referee ends it")
    check(any("POST_GAME" in t for n, t in pub.read(1.5) if n == "GameState"), "GameState POST_GAME on the public peer")


def check_report(run_dir):
    r = json.load(open(os.path.join(run_dir, "report.json")))
    check(r.get("final_phase") == 40, "report: final phase POST_GAME")
    st = (r.get("gateway_stats") or [{}])[-1]
    rej, rec = st.get("rejected", {}), st.get("received", {})
    for reason in ("unknown message type", "bad protobuf", "wrong cipher", "bad frame version", "wrong channel"):
        check(rej.get(reason, 0) >= 1, "report: refusal counted as '%s' (%s)" % (reason, rej.get(reason)))
    warned = st.get("warned", {})
    for kind in ("clock offset", "no team colour", "another refbox"):
        check(warned.get(kind) == 1, "report: warning '%s' counted once (%s)" % (kind, warned.get(kind)))
    for msg, n in (("SetTeamName", 1), ("SetGamePhase", 3), ("MachineReport", 1), ("PrepareMachine", 1), ("BeaconSignal", 9)):
        check(rec.get(msg, 0) >= n, "report: %s received %s time(s), expected >= %d" % (msg, rec.get(msg), n))


def main():
    for t in ("GameState", "BeaconSignal", "PrepareMachine", "MachineReportInfo"):
        if t not in TYPES:
            sys.exit("interop_test: no %s.proto with a CompType in %s" % (t, PROTO_DIR))
    tmp = tempfile.mkdtemp(prefix="rcll-interop-")
    scen, run_dir = os.path.join(tmp, "interop.yaml"), os.path.join(tmp, "run")
    with open(scen, "w") as f:
        f.write(SCENARIO % dict(src=SOURCE_DIR, **{"b%d" % k: BASE + k for k in range(7)}))
    game = subprocess.Popen([BENCH, "run", scen, "--inproc", "--quiet", "--no-frames", "--out", run_dir],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        tcp = None
        for _ in range(150):
            if game.poll() is not None:
                break
            try:
                tcp = Tcp(BASE)
                break
            except OSError:
                time.sleep(0.2)
        if tcp is None:
            out = game.communicate(timeout=30)[0] if game.poll() is not None else ""
            print("FAIL  no TCP server on %d: %s (test files kept in %s)" % (BASE, out, tmp))
            return 1
        play(tcp)
        try:
            out = game.communicate(timeout=60)[0]
        except subprocess.TimeoutExpired:
            game.kill()
            out = game.communicate()[0]
        check(game.returncode == 0, "rcll-bench ends on its own after POST_GAME, exit %s" % game.returncode)
        if game.returncode != 0:
            print(out)
        if os.path.exists(os.path.join(run_dir, "report.json")):
            check_report(run_dir)
        else:
            check(False, "report.json written")
    finally:
        if game.poll() is None:
            game.kill()
            game.wait()
    print("%d check(s) failed" % check.failed)
    if not check.failed:
        shutil.rmtree(tmp, ignore_errors=True)
    else:
        print("test files kept in %s" % tmp)
    return 1 if check.failed else 0


if __name__ == "__main__":
    sys.exit(main())
