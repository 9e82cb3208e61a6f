-- eco-lookahead.lua - a look-ahead eco driver for evsim (evsim-controller(7)).
--
--   evsim run --controller lua:decks/eco-lookahead.lua --summary
--   evsim compare --controller lua:decks/eco-lookahead.lua
--
-- What an economical driver does with a trace to read: it rides the lower
-- half of the tolerance band (less speed is less drag and less energy), it
-- reads the schedule ahead and lifts off early for a slowdown it sees coming,
-- coasting rather than braking, and it presses the pedal gently, a little
-- more each sample, instead of stamping on it.  It brakes only when coasting
-- would leave it above the band.

local BAND = 3.2          -- the tolerance band, km/h either side (2 mph)
local UNDER = 1.0         -- ride this far under the schedule, km/h
local MARGIN = 0.8        -- keep this far inside the band, km/h
local AHEAD_S = 5         -- look this far ahead for a slowdown, s
local COAST_KMH_S = 1.0   -- the car slows about this much coasting, km/h per s
local KP = 0.06           -- accelerator per km/h of error
local KA = 0.08           -- accelerator per km/h per s the schedule climbs
local RISE = 0.1          -- the pedal goes down at most this much a sample
local HOLD = 1 / 112      -- accelerator per km/h that holds a speed (about)

local pedal = 0

function init(deck)
  HOLD = 1 / deck.max_speed_kmh
end

local function clamp(x, lo, hi)
  if x < lo then return lo elseif x > hi then return hi else return x end
end

-- Is a slowdown ahead that coasting from here follows inside the band,
-- second by second?
local function coast_now(s)
  local slowing = false
  for k = 1, AHEAD_S do
    local v = s.schedule_at(s.t + k)
    local coasted = math.max(s.speed_kmh - COAST_KMH_S * k, 0)
    if coasted < v - BAND + MARGIN or coasted > v + BAND - MARGIN then
      return false
    end
    slowing = slowing or v < s.speed_kmh - 1
  end
  return slowing
end

function control(s)
  local now = s.schedule_at(s.t + 0.5)
  local want = math.max(now - UNDER, 0)
  local e = want - s.speed_kmh

  if now < 0.5 and s.speed_kmh < 3 then
    pedal = 0
    return 0, s.speed_kmh > 0.1 and 0.3 or 0
  end
  if s.speed_kmh > now + BAND - 0.8 then
    pedal = 0
    return 0, clamp((s.speed_kmh - now - BAND + 1.5) * 0.1, 0.05, 1)
  end
  if e < 0 and coast_now(s) then
    pedal = 0
    return 0, 0
  end
  local climb = math.max(s.schedule_at(s.t + 1.5) - s.schedule_at(s.t + 0.5), 0)
  local target = clamp(HOLD * want + KA * climb + KP * e, 0, 1)
  -- Gently down, at once up.
  if target > pedal then
    pedal = math.min(target, pedal + RISE)
  else
    pedal = target
  end
  -- Near the band's bottom: press on, whatever it costs.
  if s.speed_kmh < now - BAND + MARGIN then
    pedal = 1
  end
  return pedal, 0
end
