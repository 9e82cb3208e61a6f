#!/usr/bin/env python3
"""lost_terminal.py EVSIM DATA - the dashboard's terminal goes away without
a hang-up: evsim runs on a pseudo-terminal that is not its controlling
terminal (so closing it sends no SIGHUP), draws, steps a drive, and then
the terminal's far side is closed, so that its writes fail (EIO) and its
reads see the end.  Prints how evsim ended and how long it took; exits 0
if it ended within 10 s, on its own."""
import glob
import os
import re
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


def read_until(done, seconds=20.0):
    """What evsim wrote until done(what it wrote) holds, or seconds passed (a
    slow build on a loaded machine takes its time; nothing here guesses it)."""
    got = b""
    end = time.time() + seconds
    while not done(got) and time.time() < end:
        r, _, _ = select.select([master], [], [], 0.1)
        if r:
            try:
                got += os.read(master, 65536)
            except OSError:
                break
    return got


def stepped():
    """Has the journal noted a step past t = 0 (it is written before the
    frame that shows it)?"""
    for path in glob.glob(os.path.join(data, "evsim", "journal", "drive-*.journal")):
        with open(path, "rb") as f:
            if re.search(rb"^at [1-9]", f.read(), re.MULTILINE):
                return True
    return False


def fail(why, screen):
    print(why, screen[-200:])
    proc.kill()
    sys.exit(1)


screen = read_until(lambda got: b"armature" in got)
if b"armature" not in screen:
    fail("evsim did not draw its dashboard:", screen)
# Three seconds at full pedal: a drive begun, so its journal is kept.
os.write(master, b"9>>>")
screen = read_until(lambda got: stepped())
if not stepped():
    fail("evsim did not step the drive:", screen)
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
