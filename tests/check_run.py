#!/usr/bin/python3
"""Runs one csph scene and checks fields of its summary line against bounds.
Usage: check_run.py [--expect KEY<BOUND | KEY>BOUND | KEY=VALUE]... -- CSPH_OPTIONS...
Example: check_run.py --expect 'l1_rho<0.017' --expect 'denergy<1e-12' -- -scene paper32"""
import sys
import csphtest as T

args = sys.argv[1:]
split = args.index("--")
expects, options = args[:split:], args[split + 1:]
expects = [e for k, e in enumerate(expects) if k % 2 == 1 and expects[k - 1] == "--expect"]
s, _, _ = T.run(options)
T.check("summary line present", bool(s))
for e in expects:
    for op in "<>=":
        if op in e:
            key, bound = e.split(op, 1)
            break
    value = s.get(key)
    if op == "<":
        T.below(key, value, float(bound))
    elif op == ">":
        T.above(key, value, float(bound))
    else:
        T.check("%s == %s" % (key, bound), str(value) == bound or (isinstance(value, float) and value == float(bound)), "= %s" % value)
T.finish()
