#!/usr/bin/python3
"""Stress: what bench/fuzz.py found, as tests. Each case states the correct behaviour (bad input:
exit 1 with a 'csph error' line naming the problem, no output file; never a signal). Cases that csph
still gets wrong are listed in KNOWN (reported, not yet fixed): while they misbehave they print XFAIL
and do not fail the suite; once fixed they print XPASS -- then move them out of KNOWN. With
CSPH_STRESS_STRICT=1 in the environment an XFAIL counts as a failure.
Also a small fuzz run (bench/fuzz.py, 8 runs, fixed seed) that must show no crash, hang or silent NaN."""
import os
import subprocess
import sys
import tempfile
import stresslib as S
from stresslib import T

STRICT = os.environ.get("CSPH_STRESS_STRICT", "1") == "1"  # all findings are fixed: a regression fails
TOROR1 = "-scene_region1"
# (label, args, message expected in the error, known-wrong behaviour today). The overflowing counts are
# beyond even a 64-bit PetscInt (1e20, 400 x 1e17), so that no fix can turn them into a huge allocation.
CASES = [
    ("region n beyond the integer range (1e20)", ["-scene", "toro1", TOROR1, "0.5,1,1e20,0.125,0,0.1,1.4"], "n",
     "exit 0 with region 1 silently dropped (n=400): the cast of n to PetscInt overflows"),
    ("refine overflowing the particle count (1e17)", ["-scene", "toro1", "-scene_refine", "1e17"], "refine",
     "SIGSEGV (exit 59 via MPI_ABORT): every region's n overflows PetscInt"),
    ("region with 8 values", ["-scene", "toro1", TOROR1, "0.5,1,50,0.125,0,0.1,1.4,99"], "needs 7 values",
     "exit 0: the 8th value is silently ignored"),
    ("-sph_energy without a value", ["-scene", "toro1", "-scene_refine", "0.1", "-sph_energy"], "-sph_energy",
     "exit 0 with energy=internal (the first list entry), not the default"),
    ("-sph_riemann without a value", ["-scene", "toro1", "-scene_refine", "0.1", "-sph_riemann"], "-sph_riemann",
     "exit 0 with riemann=acoustic (the first list entry)"),
    ("-sph_scheme without a value", ["-scene", "toro1", "-scene_refine", "0.1", "-sph_scheme"], "-sph_scheme",
     "exit 0 with scheme=paper (the first list entry)"),
    ("-sph_cfl without a value", ["-scene", "toro1", "-scene_refine", "0.1", "-sph_cfl"], "-sph_cfl",
     "exit 0, the option silently ignored"),
    ("-scene_refine without a value", ["-scene", "toro1", "-scene_refine"], "-scene_refine",
     "exit 0, the option silently ignored"),
]
KNOWN = set()  # all of them misbehaved before they were fixed (option value checks, particle-count limit)

xfail = 0
with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "out.csv")
    for label, args, message, known in CASES:
        proc = subprocess.run([T.CSPH] + args + ["-ts_max_time", "0.01", "-final_csv", out], capture_output=True, text=True, timeout=60, cwd=tmp)
        text = proc.stdout + proc.stderr
        ok = proc.returncode == 1 and "csph error" in text and message in text and not os.path.exists(out)
        if ok:
            T.check("%s: refused (exit 1, message '%s', no output)%s" % (label, message, " -- XPASS: remove from KNOWN" if label in KNOWN else ""), True)
        elif label in KNOWN and not STRICT:
            xfail += 1
            print("XFAIL %s: exit %d (known: %s)" % (label, proc.returncode, known))
        else:
            T.check("%s: refused (exit 1, message '%s', no output)" % (label, message), False, "(exit %d)" % proc.returncode)
        if os.path.exists(out):
            os.remove(out)

    # -final_csv without a value: must be refused before the run; today the run completes, then fails
    # renaming its temporary file and leaves .tmp.PID in the working directory
    label = "-final_csv without a value"
    proc = subprocess.run([T.CSPH, "-scene", "toro1", "-scene_refine", "0.1", "-final_csv"], capture_output=True, text=True, timeout=60, cwd=tmp)
    stray = [f for f in os.listdir(tmp) if f.startswith(".tmp")]
    ok = proc.returncode == 1 and "csph summary" not in proc.stdout and not stray
    if ok or STRICT:
        T.check("%s: refused before the run, no stray file" % label, ok, "(exit %d, stray %s)" % (proc.returncode, stray))
    else:
        xfail += 1
        print("XFAIL %s: exit %d, summary printed: %s, stray files %s (known: the path is checked after the run)" % (
            label, proc.returncode, "csph summary" in proc.stdout, stray))

# fuzz run 361 (seed 2026): the exact pair solver gives a NaN velocity on a state of this run (cold
# regions, p = 0 and 5e-6, colliding at |u| ~ 5-14); auto and dukowicz finish it. Correct: finishes.
FUZZ361 = ["-scene_name", "fuzz361", "-scene_regions", "4", "-scene_bc_left", "free", "-scene_bc_right", "wall", "-ts_max_time", "0.0018890640548500726",
           "-scene_region0", "-1.0,0.004477957607525784,20,0.007135032816491182,0.0,153.90354945707148,3.0",
           "-scene_region1", "0.004477957607525784,0.5296824836302225,3,0.9031931861486403,-14.463962669463202,6.388772455792429e-06,3.0",
           "-scene_region2", "0.5296824836302225,1.4704067784104888,40,0.3245410663356337,5.5603778728634055,4.798935800427725e-06,3.0",
           "-scene_region3", "1.4704067784104888,2.2905981409640255,26,158.460790200706,0.0,0.0,3.0"]
S.finished("fuzz 361, default solver", FUZZ361, drift={"dmass": 1e-13})
result = S.run(FUZZ361 + ["-sph_riemann", "exact"])
if result[0] == 0 or STRICT:
    S.finished("fuzz 361, -sph_riemann exact", FUZZ361, drift={"dmass": 1e-13}, result=result)
else:
    xfail += 1
    print("XFAIL fuzz 361, -sph_riemann exact: exit %s (known: %s)" % (result[0], [l for l in result[1].splitlines() if "csph error" in l][-1:]))
    S.clean_stop("fuzz 361, -sph_riemann exact (while it fails, it must fail cleanly)", FUZZ361, result=result)

# a small fuzz run: no crash, hang or silent NaN (a known problem above, n 1e12, counts as XFAIL)
fuzz = os.path.join(T.ROOT, "bench", "fuzz.py")
with tempfile.TemporaryDirectory() as tmp:
    path = os.path.join(tmp, "fuzz.csv")
    proc = subprocess.run([sys.executable, fuzz, "--count", "8", "--seed", "11", "--timeout", "30", "--csph", T.CSPH, "--out", path],
                          capture_output=True, text=True, timeout=900)
    print((proc.stdout + proc.stderr).strip())
    rows = S.read_rows(path) if os.path.exists(path) else []
    T.check("fuzz, 8 runs (seed 11): completed", len(rows) == 8)
    bad = [r for r in rows if r["outcome"] in ("CRASH", "HANG", "SILENT_NAN", "SILENT_BAD")]
    known = [r for r in bad if r["input"] == "invalid: n 1e12" and not STRICT]
    xfail += len(known)
    T.check("fuzz, 8 runs (seed 11): no crash, hang or silent NaN beyond the known ones", len(bad) == len(known),
            "(%d bad, %d known)" % (len(bad), len(known)))
print("%d known problems (XFAIL, reported)" % xfail)
T.finish()
