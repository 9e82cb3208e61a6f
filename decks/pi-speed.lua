-- pi-speed.lua - a PI speed controller for evsim (evsim-controller(7)).
--
--   evsim run --controller lua:decks/pi-speed.lua --summary
--   evsim drive --controller lua:decks/pi-speed.lua      (u hands it the wheel)
--
-- It aims at the schedule a little ahead (the car answers the pedal late),
-- feeds forward the pedal that holds that speed on the level, and corrects
-- the error with a proportional and an integral term.  The integral stops
-- (anti-windup) while the stage is at its limit or the pedal is pinned, so a
-- long climb does not leave it wound up for the descent after.  Faster than
-- the set point with the pedal off, it brakes in proportion.

sample_hz = 8            -- calls of control a second (8 is the test bed's rate)

local KP = 0.08          -- accelerator per km/h of error
local KI = 0.02          -- accelerator per km/h s of the error's integral
local LOOK_S = 1.0       -- aim this far ahead on the schedule, s
local HOLD = 1 / 112     -- accelerator per km/h that holds a speed on the level (about)
local BRAKE_PER_KMH = 0.08

local integral = 0

function init(deck)
  -- The deck's design limit scales the feed-forward.  (The full pedal holds
  -- deck.top_speed_kmh, less than the limit on most cars; this law was
  -- tuned with the limit, and keeps it.)
  HOLD = 1 / deck.max_speed_kmh
end

local function clamp(x, lo, hi)
  if x < lo then return lo elseif x > hi then return hi else return x end
end

function control(s)
  local want = s.schedule_at(s.t + LOOK_S)
  local e = want - s.speed_kmh
  local u = HOLD * want + KP * e + KI * integral

  if want < 0.5 and s.speed_kmh < 3 then
    integral = 0
    return 0, s.speed_kmh > 0.1 and 0.3 or 0     -- stopping: hold the car
  end
  if u <= 0 then
    integral = math.max(integral + e * s.dt, 0)
    return 0, clamp(-e * BRAKE_PER_KMH, 0, 1)
  end
  -- Integrate only where it can help: not against a limit or a pinned pedal.
  if not (s.limited or u >= 1) or e < 0 then
    integral = clamp(integral + e * s.dt, -50, 50)
  end
  return clamp(u, 0, 1), 0
end
