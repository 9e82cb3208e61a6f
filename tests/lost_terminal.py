#!/usr/bin/env python3
"""lost_terminal.py EVSIM DATA - the dashboard's terminal goes away without
a hang-up: evsim runs on a pseudo-terminal that is not its controlling
terminal (so closing it sends no SIGHUP), draws, steps a drive, and then
the terminal's far side is closed, so that its writes fail (EIO) and its
reads see the end.  Prints how evsim ended and how long it took; exits 0
if it ended within 10 s, on its own."""
import os
import select
import subprocess
import sys
import time

evsim, data = sys.argv[1], sys.argv[2]
master, slave = os.openpty()
env = dict(os.environ, TERM="xterm-256color", LANG="C.UTF-8", XDG_DATA_HOME=data)
env.pop("LC_ALL", None)
# A session of its own without a controlling terminal: the pty is only its
# stdin, stdout and stderr.
proc = subprocess.Popen([evsim, "--paused"], stdin=slave, stdout=slave, stderr=slave,
                        env=env, start_new_session=True, close_fds=True)
os.close(slave)


def read_for(seconds):
    """What evsim wrote within seconds."""
    got = b""
    end = time.time() + seconds
    while time.time() < end:
        r, _, _ = select.select([master], [], [], 0.1)
        if r:
            try:
                got += os.read(master, 65536)
            except OSError:
                break
    return got


screen = read_for(2.0)
if b"armature" not in screen:
    print("evsim did not draw its dashboard:", screen[-200:])
    proc.kill()
    sys.exit(1)
os.write(master, b"9>>>")
read_for(1.0)
os.close(master)
start = time.time()
try:
    rc = proc.wait(timeout=10)
except subprocess.TimeoutExpired:
    proc.kill()
    print("evsim went on for 10 s with its terminal gone")
    sys.exit(1)
print("exit %d after %.1f s" % (rc, time.time() - start))
sys.exit(0)
