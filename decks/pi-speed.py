#!/usr/bin/env python3
"""pi-speed.py - a PI speed controller for evsim, as a program (evsim-controller(7)).

    evsim run --controller "exec:python3 decks/pi-speed.py" --summary
    evsim drive --controller "exec:python3 decks/pi-speed.py"

evsim starts this program and tells it the vehicle on its first line, a JSON
object with "type": "init" (init(deck)'s table in Lua: max_speed_kmh,
top_speed_kmh, ...), which asks no answer.  Then at each sample (8 a second)
it writes one JSON object: the car's state (t, speed_kmh, schedule_kmh,
armature_a, limited, ...) and ahead_kmh, the schedule 1, 2, ... 10 s ahead.
The program answers each with one line, {"accel": A, "brake": B}, each from
0 to 1, and waits for the next.  Only the standard library is used.  Anything written to
standard error reaches evsim's status line (or its stderr in a batch run).

The law is decks/pi-speed.lua's: aim one second ahead, feed forward the pedal
that holds that speed, correct with P and I, stop integrating at a limit, and
brake in proportion when faster than the set point with the pedal off.
"""
import json
import sys

KP = 0.08            # accelerator per km/h of error
KI = 0.02            # accelerator per km/h s of the error's integral
HOLD = 1 / 112       # accelerator per km/h that holds a speed on the level (about):
                     # set from the vehicle's first line, as pi-speed.lua's init does
BRAKE_PER_KMH = 0.08


def clamp(x, lo, hi):
    return lo if x < lo else hi if x > hi else x


def main():
    global HOLD
    integral = 0.0
    for line in sys.stdin:
        s = json.loads(line)
        if s.get("type") == "init":
            HOLD = 1 / s["max_speed_kmh"]     # the vehicle, first: no answer
            continue
        want = s["ahead_kmh"][0]          # the schedule 1 s ahead
        e = want - s["speed_kmh"]
        u = HOLD * want + KP * e + KI * integral
        if want < 0.5 and s["speed_kmh"] < 3:
            integral = 0.0
            accel, brake = 0.0, 0.3 if s["speed_kmh"] > 0.1 else 0.0
        elif u <= 0:
            integral = max(integral + e * s["dt"], 0.0)
            accel, brake = 0.0, clamp(-e * BRAKE_PER_KMH, 0.0, 1.0)
        else:
            if not (s["limited"] or u >= 1) or e < 0:
                integral = clamp(integral + e * s["dt"], -50.0, 50.0)
            accel, brake = clamp(u, 0.0, 1.0), 0.0
        # One line back, flushed at once: evsim waits for it.
        print(json.dumps({"accel": accel, "brake": brake}), flush=True)


if __name__ == "__main__":
    main()
