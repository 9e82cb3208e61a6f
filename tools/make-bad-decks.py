#!/usr/bin/env python3
"""make-bad-decks.py - write the corpus of bad decks in tests/bad-decks/.

Each case takes a shipped deck, breaks it one way, and states the message
`evsim check` must give for it (DECK stands for the deck's path; {L:text} for
the number of the first line of the broken deck that starts with text, and
{END} for its last line).  tests/bad_decks.sh checks every NAME.deck against
NAME.expect.  Run from the top of the tree after changing a shipped deck:

    python3 tools/make-bad-decks.py
"""
import os
import re

DECKS = "decks"
OUT = os.path.join("tests", "bad-decks")


def load(name):
    with open(os.path.join(DECKS, name), "rb") as f:
        return f.read().decode("utf-8")


def sub(text, old, new, count=1):
    assert old in text, old
    return text.replace(old, new, count)


def after(text, line_start, extra):
    """Insert extra (a whole line) after the first line starting with line_start."""
    lines = text.split("\n")
    for i, line in enumerate(lines):
        if line.startswith(line_start):
            lines.insert(i + 1, extra)
            return "\n".join(lines)
    raise AssertionError(line_start)


def drop_line(text, line_start):
    lines = text.split("\n")
    for i, line in enumerate(lines):
        if line.startswith(line_start):
            del lines[i]
            return "\n".join(lines)
    raise AssertionError(line_start)


def motor_row(text, n):
    """Index (in text.split('\\n')) of the n-th row (1-based) of [motor] efficiency_pct."""
    lines = text.split("\n")
    start = next(i for i, l in enumerate(lines) if l.startswith("efficiency_pct =")
                 and i > next(j for j, m in enumerate(lines) if m == "[motor]"))
    return start + n


def edit_motor_row(text, n, fn):
    lines = text.split("\n")
    i = motor_row(text, n)
    lines[i] = fn(lines[i])
    return "\n".join(lines)


def drop_section(text, name):
    lines = text.split("\n")
    start = lines.index("[%s]" % name)
    end = start + 1
    while end < len(lines) and not lines[end].startswith("["):
        end += 1
    return "\n".join(lines[:start] + lines[end:])


REF = load("testbed.deck")
CVT = load("shunt-chopper-cvt.deck")
# The chopper car on a coastdown road load with a single-speed reducer, no engine.
COAST = drop_section(sub(sub(load("testbed-chopper.deck"),
    """drag_coefficient = 0.42
frontal_area_m2 = 1.80
payload_kg = 270                 ; four passengers; the test mass carries half
fixed_mass_kg = 325
rolling_radius_m = 0.343
rolling_coefficient = 0.0105     ; radial tyres, Fig 1
""", """road_load = coastdown
target_a_lbf = 20
target_b_lbf_per_mph = 0.2
target_c_lbf_per_mph2 = 0.02
test_mass_kg = 1300
rolling_radius_m = 0.343
"""), """type = gears
gear_ratios = 3.80 2.06 1.26 0.88
upshift_rpm = 1500
downshift_rpm = 500""", "type = single\nratio = 1.26"), "hybrid")

LI = sub(COAST, """[battery]
nominal_voltage_v = 72
mass_kg = 350""", """[battery]
type = li-ion
energy_kwh = 15
nominal_voltage_v = 72""")

CASES = [
    ("unknown-key", sub(REF, "rated_power_kw = 6.0", "rated_powr_kw = 6.0"),
     "DECK:{L:rated_powr_kw}: [motor] rated_powr_kw: unknown key; did you mean 'rated_power_kw'?"),
    ("unknown-key-far", after(REF, "drag_coefficient", "colour = red"),
     "DECK:{L:colour}: [vehicle] colour: unknown key; evsim-deck(5) lists the keys of [vehicle]"),
    ("key-in-wrong-section", after(drop_line(REF, "axle_ratio"), "base_speed_rpm", "axle_ratio = 4.13"),
     "DECK:{L:axle_ratio}: [motor] axle_ratio: unknown key in this section; it belongs in [vehicle]"),
    ("unknown-section", sub(REF, "[hybrid]", "[hybird]"),
     "DECK:{L:[hybird]}: [hybird]: unknown section; did you mean [hybrid]?"),
    ("unknown-section-far", REF + "[wheels]\ncount = 4\n",
     "DECK:{L:[wheels]}: [wheels]: unknown section; a deck has [vehicle], [environment], "
     "[transmission], [motor], [controller], [battery], [hybrid], [schedule] and [program]"),
    ("duplicate-section", REF + "[battery]\nmass_kg = 400\n",
     "DECK:{END-1}: [battery]: section appears twice (first on line {L:[battery]}); give each section once"),
    ("duplicate-key", after(REF, "payload_kg", "payload_kg = 300"),
     "DECK:{L:payload_kg = 300}: [vehicle] payload_kg: given twice (first on line {L:payload_kg}); "
     "give each key once"),
    ("missing-key", drop_line(REF, "fixed_mass_kg"),
     "DECK:{L:[vehicle]}: [vehicle] fixed_mass_kg: missing; expected fixed mass FM (kg)"),
    ("missing-section", drop_section(REF, "battery"),
     "DECK:{END}: [battery]: section missing; every deck has [vehicle], [environment], "
     "[transmission], [motor], [controller] and [battery]"),
    ("not-a-number", sub(REF, "payload_kg = 270", "payload_kg = heavy"),
     "DECK:{L:payload_kg}: [vehicle] payload_kg: expected a number (kg), got 'heavy'"),
    ("number-with-unit", sub(REF, "rated_power_kw = 6.0", "rated_power_kw = 6kW"),
     "DECK:{L:rated_power_kw}: [motor] rated_power_kw: expected a number (kW), got '6kW'"),
    ("comma-decimal", sub(REF, "frontal_area_m2 = 1.80", "frontal_area_m2 = 1,80"),
     "DECK:{L:frontal_area_m2}: [vehicle] frontal_area_m2: expected one number, got '1,80'; "
     "the decimal mark is '.'"),
    ("nan", sub(REF, "drag_coefficient = 0.42", "drag_coefficient = nan"),
     "DECK:{L:drag_coefficient}: [vehicle] drag_coefficient: expected a number, got 'nan'"),
    ("infinity", sub(REF, "axle_ratio = 4.13", "axle_ratio = inf"),
     "DECK:{L:axle_ratio}: [vehicle] axle_ratio: expected a number, got 'inf'"),
    ("hex-number", sub(REF, "mass_kg = 350", "mass_kg = 0x15e"),
     "DECK:{L:mass_kg}: [battery] mass_kg: expected a number (kg), got '0x15e'"),
    ("negative-payload", sub(REF, "payload_kg = 270", "payload_kg = -70"),
     "DECK:{L:payload_kg}: [vehicle] payload_kg: -70 is out of range: expected 0 to 50000 kg"),
    ("zero-area", sub(REF, "frontal_area_m2 = 1.80", "frontal_area_m2 = 0"),
     "DECK:{L:frontal_area_m2}: [vehicle] frontal_area_m2: 0 is out of range: expected more than 0 "
     "and at most 20 m^2"),
    ("hot-ambient", sub(REF, "ambient_temperature_c = 27", "ambient_temperature_c = 270"),
     "DECK:{L:ambient_temperature_c}: [environment] ambient_temperature_c: 270 is out of range: "
     "expected -30 to 55 deg C"),
    ("efficiency-above-100", edit_motor_row(REF, 2, lambda l: l.replace("75.0", "175.0", 1)),
     "DECK:{L:    175.0}: [motor] efficiency_pct: 175.0 is out of range: expected 1 to 100 %"),
    ("table-row-short", edit_motor_row(REF, 3, lambda l: l.rsplit(" ", 1)[0]),
     "DECK:{ROW3}: [motor] efficiency_pct: row 3 has 29 values; expected 30 (motor efficiency map, "
     "one row per speed, 10 % to 300 % of rated power)"),
    ("table-row-long", edit_motor_row(REF, 5, lambda l: l + " 80.0"),
     "DECK:{ROW5}: [motor] efficiency_pct: row 5 has 31 values; expected 30 (motor efficiency map, "
     "one row per speed, 10 % to 300 % of rated power)"),
    ("table-rows-count", edit_motor_row(REF, 10, lambda l: ""),
     "DECK:{MAPKEY}: [motor] efficiency_pct: 9 rows for 10 values in efficiency_speeds_rpm "
     "(line {L:efficiency_speeds_rpm})"),
    ("list-count-mismatch", sub(REF, "source_resistances_ohm = 0.0010 0.0040 0.0090 0.0180 0.0360",
                                "source_resistances_ohm = 0.0010 0.0040 0.0090 0.0180"),
     "DECK:{L:source_resistances_ohm}: [controller] source_resistances_ohm: 4 values for 5 values in "
     "voltage_fractions (line {L:voltage_fractions})"),
    ("too-many-gears", sub(REF, "gear_ratios = 3.80 2.06 1.26 0.88",
                           "gear_ratios = 5 4.5 3.80 3 2.06 1.5 1.26 1 0.88"),
     "DECK:{L:gear_ratios}: [transmission] gear_ratios: more than 8 values; the most is 8"),
    ("gears-not-falling", sub(REF, "gear_ratios = 3.80 2.06 1.26 0.88", "gear_ratios = 3.80 2.06 2.26 0.88"),
     "DECK:{L:gear_ratios}: [transmission] gear_ratios: ratios must fall from first gear to top gear: "
     "2.26 after 2.06"),
    ("shift-band", sub(REF, "upshift_rpm = 1500", "upshift_rpm = 400"),
     "DECK:{L:upshift_rpm}: [transmission] upshift_rpm: 400 rpm is not above downshift_rpm (500 rpm); "
     "the gearbox would hunt"),
    ("speeds-not-rising", sub(REF, "= 500 1000 1500 2000 2500", "= 500 1000 2000 1500 2500"),
     "DECK:{L:efficiency_speeds_rpm}: [motor] efficiency_speeds_rpm: speeds must increase: 1500 after 2000"),
    ("fractions-not-rising", sub(REF, "voltage_fractions = 0.167 0.333 0.500", "voltage_fractions = 0.167 0.500 0.333"),
     "DECK:{L:voltage_fractions}: [controller] voltage_fractions: fractions must increase from the "
     "first step: 0.333 after 0.5"),
    ("fraction-above-one", sub(REF, "0.500 0.667 1.000", "0.500 0.667 1.2"),
     "DECK:{L:voltage_fractions}: [controller] voltage_fractions: 1.2 is out of range: expected more "
     "than 0 and at most 1"),
    ("bad-choice", sub(REF, "type = series", "type = compound"),
     "DECK:{L:type = compound}: [motor] type: expected one of: series, shunt, pm; got 'compound'"),
    ("key-for-other-type", after(REF, "type = step", "source_resistance_ohm = 0.036"),
     "DECK:{L:source_resistance_ohm}: [controller] source_resistance_ohm: only read when "
     "[controller] type = chopper (it is step)"),
    ("cvt-key-with-gears", after(REF, "type = gears", "rated_power_kw = 20"),
     "DECK:{L:rated_power_kw = 20}: [transmission] rated_power_kw: only read when [transmission] "
     "type = cvt (it is gears)"),
    ("hybrid-gear-too-high", sub(REF, "gear = 3 ", "gear = 5 "),
     "DECK:{L:gear = 5}: [hybrid] gear: gear 5, but the gearbox has 4 gears"),
    ("hybrid-gear-fraction", sub(REF, "gear = 3 ", "gear = 2.5 "),
     "DECK:{L:gear = 2.5}: [hybrid] gear: expected a whole number, got 2.5"),
    ("hybrid-gear-with-cvt", CVT + "\n[hybrid]\nspeed_ratio = 1.95\ncoupling_efficiency_pct = 96.5\n"
                                   "engagement_speed_kmh = 45\ngear = 3\n",
     "DECK:{L:gear = 3}: [hybrid] gear: only read when [transmission] type = gears (it is cvt)"),
    ("empty-value", sub(REF, "payload_kg = 270", "payload_kg ="),
     "DECK:{L:payload_kg}: [vehicle] payload_kg: no value; expected full payload PM (the test mass "
     "carries half) (kg)"),
    ("two-values", sub(REF, "payload_kg = 270", "payload_kg = 270 300"),
     "DECK:{L:payload_kg}: [vehicle] payload_kg: expected one number, got 2 values"),
    ("no-equals", sub(REF, "payload_kg = 270", "payload 270"),
     "DECK:{L:payload 270}: expected 'key = value', a [section] header or a comment, got 'payload 270'"),
    ("unclosed-section", sub(REF, "[motor]", "[motor"),
     "DECK:{L:[motor}: section header without its closing ']'"),
    ("key-before-section", "payload_kg = 270\n" + drop_line(REF, "payload_kg"),
     "DECK:1: payload_kg: key before any section; it belongs under [vehicle]"),
    ("indented-key", sub(REF, "payload_kg = 270", "    payload_kg = 270"),
     "DECK:{L:    payload_kg}: [vehicle] frontal_area_m2: indented line 'payload_kg = 270' reads as a "
     "continuation of this key, which takes one value; start keys at the beginning of the line"),
    ("long-line", after(REF, "[vehicle]", "# " + "x" * 248),
     "DECK:{L:# xxx}: line is 250 characters long, more than 198; split a long list over indented "
     "continuation lines"),
    ("design-without-limits", sub(REF, "option = evaluate", "option = design"),
     "DECK:{L:[program]}: [program] max_discharge_pct: missing; expected design limit on battery "
     "discharge DSMAX (%)"),
    ("cruise-without-speed", sub(REF, "cycle = udds", "cycle = cruise"),
     "DECK:{L:[schedule]}: [schedule] cruise_speed_kmh: missing; expected cruise speed (km/h)"),
    ("repeat-word", after(REF, "cycle = udds", "repeat = forever"),
     "DECK:{L:repeat}: [schedule] repeat: expected a whole number of passes from 1 to 100000, or "
     "until-empty; got 'forever'"),
    ("shunt-past-no-load", sub(CVT, "k_star_ohm_per_rpm = 6.338e-3", "k_star_ohm_per_rpm = 7e-3"),
     "DECK:{L:k_star_ohm_per_rpm}: [motor] k_star_ohm_per_rpm: a shunt motor with this k* is past its "
     "no-load speed at its base speed (n k* = 21 ohm is not below R_f = 20 ohm)"),
    ("cvt-rows-count", drop_line(CVT, "    " + CVT.split("efficiency_pct =\n    ")[1].split("\n")[0]),
     "DECK:{L:efficiency_pct}: [transmission] efficiency_pct: 9 rows for 10 values in speed_ratios "
     "(line {L:speed_ratios})"),
    ("cut-in-map", "\n".join(REF.split("\n")[:motor_row(REF, 4)]) + "\n" + REF.split("\n")[motor_row(REF, 4)][:80],
     "DECK:{END}: [motor] efficiency_pct: row {CUTROW} has {CUTN} values; expected 30 (motor efficiency "
     "map, one row per speed, 10 % to 300 % of rated power)"),
    ("coastdown-with-drag", after(COAST, "road_load", "drag_coefficient = 0.3"),
     "DECK:{L:drag_coefficient}: [vehicle] drag_coefficient: only read when [vehicle] road_load = "
     "report (it is coastdown)"),
    ("coastdown-without-c", drop_line(COAST, "target_c_lbf_per_mph2"),
     "DECK:{L:[vehicle]}: [vehicle] target_c_lbf_per_mph2: missing; expected coastdown coefficient C "
     "(lbf/mph^2)"),
    ("coastdown-test-mass-range", sub(COAST, "test_mass_kg = 1300", "test_mass_kg = 50"),
     "DECK:{L:test_mass_kg}: [vehicle] test_mass_kg: 50 is out of range: expected 100 to 50000 kg"),
    ("road-load-word", sub(COAST, "road_load = coastdown", "road_load = dyno"),
     "DECK:{L:road_load}: [vehicle] road_load: expected one of: report, coastdown; got 'dyno'"),
    ("reducer-ratio-range", sub(COAST, "ratio = 1.26", "ratio = 31"),
     "DECK:{L:ratio}: [transmission] ratio: 31 is out of range: expected 0.2 to 30"),
    ("reducer-with-gears", after(COAST, "ratio = 1.26", "gear_ratios = 3 2 1"),
     "DECK:{L:gear_ratios}: [transmission] gear_ratios: only read when [transmission] type = gears "
     "(it is single)"),
    ("reducer-efficiency-range", after(COAST, "ratio = 1.26", "reducer_efficiency_pct = 101"),
     "DECK:{L:reducer_efficiency_pct}: [transmission] reducer_efficiency_pct: 101 is out of range: "
     "expected 50 to 100 %"),
    ("reducer-mass-factor-range", after(COAST, "ratio = 1.26", "rotating_mass_factor = 0.9"),
     "DECK:{L:rotating_mass_factor}: [transmission] rotating_mass_factor: 0.9 is out of range: "
     "expected 1 to 2"),
    ("li-ion-without-energy", drop_line(LI, "energy_kwh"),
     "DECK:{L:[battery]}: [battery] energy_kwh: missing; expected usable energy (kWh)"),
    ("li-ion-energy-range", sub(LI, "energy_kwh = 15", "energy_kwh = 0"),
     "DECK:{L:energy_kwh}: [battery] energy_kwh: 0 is out of range: expected 0.1 to 1000 kWh"),
    ("li-ion-empty-window", after(after(LI, "energy_kwh", "soc_min_pct = 50"), "energy_kwh",
                                  "soc_max_pct = 50"),
     "DECK:{L:soc_max_pct}: [battery] soc_max_pct: 50 % is not above soc_min_pct (50 %): no "
     "usable window"),
    ("li-ion-resistance-range", after(LI, "energy_kwh", "r0_ohm_ah = 0"),
     "DECK:{L:r0_ohm_ah}: [battery] r0_ohm_ah: 0 is out of range: expected more than 0 and at "
     "most 1 ohm Ah"),
    ("li-ion-key-with-lead-acid", after(COAST, "mass_kg = 350", "energy_kwh = 15"),
     "DECK:{L:energy_kwh}: [battery] energy_kwh: only read when [battery] type = li-ion (it is "
     "lead-acid)"),
    ("lead-acid-without-voltage", drop_line(COAST, "nominal_voltage_v"),
     "DECK:{L:[battery]}: [battery] nominal_voltage_v: missing; expected nominal pack voltage "
     "VNOM (V)"),
    ("comments-only", "# nothing but a comment\n; and another\n\n",
     "evsim: DECK: empty deck: no sections; a deck starts with [vehicle] (see evsim-deck(5))"),
]

# Decks that are not text: bytes, not str.
BINARY = [
    ("binary-nul", REF.encode()[:200] + b"\x00\x01\x02" + REF.encode()[200:],
     "DECK:{LB}: binary data (byte 0x00 at offset 200); a deck is plain text"),
    ("latin-1", REF.encode().replace("§".encode(), b"\xa7", 1),
     "DECK:{LS}: not UTF-8 text (byte 0xa7 at offset {OS}); a deck is plain text"),
    ("empty", b"", "evsim: DECK: empty deck: no sections; a deck starts with [vehicle] (see evsim-deck(5))"),
]


def line_of(text, start):
    for i, line in enumerate(text.split("\n"), 1):
        if line.startswith(start):
            return i
    raise AssertionError("no line starts with %r" % start)


def fill(expect, text):
    lines = text.split("\n")
    end = len(lines) - 1 if text.endswith("\n") else len(lines)
    expect = expect.replace("{END-1}", str(end - 1)).replace("{END}", str(end))
    if "{ROW" in expect or "{MAPKEY}" in expect:
        key = next(i for i, l in enumerate(lines) if l.startswith("efficiency_pct =")) + 1
        expect = expect.replace("{MAPKEY}", str(key))
        for n in range(1, 11):
            expect = expect.replace("{ROW%d}" % n, str(key + n))
    if "{CUTROW}" in expect:
        key = next(i for i, l in enumerate(lines) if l.startswith("efficiency_pct ="))
        expect = expect.replace("{CUTROW}", str(len(lines) - 1 - key))
        expect = expect.replace("{CUTN}", str(len(lines[-1].split())))
    return re.sub(r"\{L:([^}]*)\}", lambda m: str(line_of(text, m.group(1))), expect)


def main():
    os.makedirs(OUT, exist_ok=True)
    for name in os.listdir(OUT):
        os.remove(os.path.join(OUT, name))
    for name, text, expect in CASES:
        with open(os.path.join(OUT, name + ".deck"), "w") as f:
            f.write(text)
        with open(os.path.join(OUT, name + ".expect"), "w") as f:
            f.write(fill(expect, text) + "\n")
    for name, data, expect in BINARY:
        with open(os.path.join(OUT, name + ".deck"), "wb") as f:
            f.write(data)
        lb = data[:200].count(b"\n") + 1
        ls = data[:data.find(b"\xa7")].count(b"\n") + 1 if b"\xa7" in data else 0
        os_ = data.find(b"\xa7")
        expect = expect.replace("{LB}", str(lb)).replace("{LS}", str(ls)).replace("{OS}", str(os_))
        with open(os.path.join(OUT, name + ".expect"), "w") as f:
            f.write(expect + "\n")
    print("%d bad decks in %s" % (len(CASES) + len(BINARY), OUT))


if __name__ == "__main__":
    main()
