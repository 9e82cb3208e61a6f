#!/usr/bin/env python3
"""epa-check.py - evsim's car of today against the EPA's own tests.

For each electric car of the EPA's 2022 test car list ("Data on Cars used for
Testing Fuel Economy", www.epa.gov/compliance-and-fuel-economy-data), a deck
made from the list's own fields alone - its equivalent test weight, its target
coefficients A, B and C and its rated horsepower - set on the Model 3 deck
(one generic motor map, one cell, one charger for every car), run through
`evsim label --json`; its unadjusted UDDS and HWFET MPGe against the
charge-depleting tests the EPA measured.  Prints each car's errors and the four
figures: the median error and the share of cars within 10 % on each cycle.

    tools/epa-check.py EVSIM [LIST.csv] [--deck DECK] [--set KEY=VALUE]... [--json]

--set applies one more key to every car alike (to see what a generic choice
does; nothing here is set per car but the list's fields).

LIST.csv is the EPA's list as it publishes it, or tools/epa-2022-ev.csv (the
electric cars' rows of the 2022 list, the fields used here), the default.
"""
import csv
import json
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
LB_PER_KG = 2.20462262
KW_PER_HP = 0.745699872


def mpge(value):
    """The list's figure as MPGe.  Every electric row says "MPG", but some
    makers' rows (Hyundai, Kia, Rivian, some of Ford's) carry kWh/100 mi: no
    car of 2022 gets below 60 MPGe on these tests, and read as kWh/100 mi
    those rows agree with their siblings'."""
    return value if value >= 60.0 else 3370.5 / value


def rows_of_epa_list(path):
    """The electric cars of a list in the EPA's own columns: one row per
    test vehicle with both charge-depleting results."""
    cars = {}
    with open(path, encoding="utf-8-sig", newline="") as f:
        for r in csv.DictReader(f):
            if r.get("Test Fuel Type Description") != "Electricity":
                continue
            proc = r.get("Test Procedure Description", "")
            if proc not in ("Charge Depleting UDDS", "Charge Depleting Highway"):
                continue
            try:
                value = float(r["RND_ADJ_FE"])
                car = {
                    "make": r["Represented Test Veh Make"],
                    "model": r["Represented Test Veh Model"],
                    "id": r["Test Vehicle ID"],
                    "etw_lb": float(r["Equivalent Test Weight (lbs.)"]),
                    "a": float(r["Target Coef A (lbf)"]),
                    "b": float(r["Target Coef B (lbf/mph)"]),
                    "c": float(r["Target Coef C (lbf/mph**2)"]),
                    "hp": float(r["Rated Horsepower"]),
                }
            except (KeyError, ValueError):
                continue
            key = (car["make"], car["model"], car["id"], r["Test Veh Configuration #"])
            c = cars.setdefault(key, car)
            c["udds" if proc.endswith("UDDS") else "hwy"] = mpge(value)
    return [c for c in cars.values() if "udds" in c and "hwy" in c]


def rows_of_extract(path):
    """tools/epa-2022-ev.csv: the same fields, one car a row, # comments."""
    with open(path, encoding="utf-8", newline="") as f:
        lines = [l for l in f if not l.startswith("#")]
    out = []
    for r in csv.DictReader(lines):
        out.append({"make": r["make"], "model": r["model"], "id": r["id"],
                    "etw_lb": float(r["etw_lb"]), "a": float(r["a_lbf"]),
                    "b": float(r["b_lbf_per_mph"]), "c": float(r["c_lbf_per_mph2"]),
                    "hp": float(r["rated_hp"]), "udds": float(r["udds_mpge"]),
                    "hwy": float(r["hwy_mpge"])})
    return out


def label(evsim, deck, car, extra):
    sets = {
        "vehicle.test_mass_kg": car["etw_lb"] / LB_PER_KG,
        "vehicle.target_a_lbf": car["a"],
        "vehicle.target_b_lbf_per_mph": car["b"],
        "vehicle.target_c_lbf_per_mph2": car["c"],
        "motor.peak_power_kw": car["hp"] * KW_PER_HP,
    }
    cmd = [evsim, "label", deck, "--json"]
    for k, v in sets.items():
        cmd += ["--set", "%s=%.9g" % (k, v)]
    for kv in extra:
        cmd += ["--set", kv]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        return None, p.stderr.strip()
    return json.loads(p.stdout), None


def main(argv):
    opts = argv[1:]
    extra, rest, i = [], [], 0
    while i < len(opts):
        if opts[i] in ("--set", "--deck") and i + 1 < len(opts):
            if opts[i] == "--set":
                extra.append(opts[i + 1])
            else:
                rest += opts[i:i + 2]
            i += 2
            continue
        rest.append(opts[i])
        i += 1
    opts = rest
    args = [a for a in opts if not a.startswith("--") and (opts.index(a) == 0
                                                           or opts[opts.index(a) - 1] != "--deck")]
    if not args:
        sys.exit(__doc__)
    evsim = args[0]
    path = args[1] if len(args) > 1 else os.path.join(HERE, "epa-2022-ev.csv")
    deck = os.path.join(HERE, "..", "decks", "tesla-model3-rwd-2022.deck")
    if "--deck" in opts:
        deck = opts[opts.index("--deck") + 1]
    with open(path, encoding="utf-8-sig") as f:
        head = f.readline()
    cars = rows_of_epa_list(path) if "Model Year" in head else rows_of_extract(path)
    results = []
    for car in sorted(cars, key=lambda c: (c["make"], c["model"], c["id"])):
        got, why = label(evsim, deck, car, extra)
        if got is None:
            print("%-12s %-40s refused: %s" % (car["make"], car["model"], why))
            continue
        eu = got["udds_unadjusted_mpge"] / car["udds"] - 1.0
        eh = got["hwfet_unadjusted_mpge"] / car["hwy"] - 1.0
        results.append((car, got, eu, eh))
    if "--json" not in opts:
        print("%-12s %-42s %5s %5s %6s %6s %6s %6s %6s %6s" % (
            "make", "model", "ETW", "hp", "UDDS", "model", "err%", "HWY", "model", "err%"))
        for car, got, eu, eh in results:
            print("%-12s %-42s %5.0f %5.0f %6.1f %6.1f %+6.1f %6.1f %6.1f %+6.1f" % (
                car["make"][:12], car["model"][:42], car["etw_lb"], car["hp"], car["udds"],
                got["udds_unadjusted_mpge"], 100 * eu, car["hwy"],
                got["hwfet_unadjusted_mpge"], 100 * eh))
    if not results:
        sys.exit("no cars")
    au = [abs(r[2]) for r in results]
    ah = [abs(r[3]) for r in results]
    figures = {
        "cars": len(results),
        "udds_median_error_pct": 100 * statistics.median(au),
        "udds_within_10_pct": 100 * sum(e < 0.10 for e in au) / len(au),
        "hwfet_median_error_pct": 100 * statistics.median(ah),
        "hwfet_within_10_pct": 100 * sum(e < 0.10 for e in ah) / len(ah),
        "udds_mean_signed_error_pct": 100 * statistics.mean(r[2] for r in results),
        "hwfet_mean_signed_error_pct": 100 * statistics.mean(r[3] for r in results),
    }
    if "--json" in opts:
        print(json.dumps(figures))
    else:
        print()
        print("%d cars: UDDS median error %.1f %%, %.0f %% within 10 %%; "
              "HWFET median error %.1f %%, %.0f %% within 10 %%" % (
                  figures["cars"], figures["udds_median_error_pct"],
                  figures["udds_within_10_pct"], figures["hwfet_median_error_pct"],
                  figures["hwfet_within_10_pct"]))
        print("mean signed error: UDDS %+.1f %%, HWFET %+.1f %%" % (
            figures["udds_mean_signed_error_pct"], figures["hwfet_mean_signed_error_pct"]))


if __name__ == "__main__":
    main(sys.argv)
