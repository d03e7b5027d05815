"""Shared pieces of csph's benchmark scripts: the integrator list and an atomic CSV writer."""
import csv
import os
import sys

# name -> csph options, one entry per integrator the benchmarks compare (docs/integrators.md)
INTEGRATORS = {
    "rk/1fe": ["-ts_type", "rk", "-ts_rk_type", "1fe"],
    "rk/2a": ["-ts_type", "rk", "-ts_rk_type", "2a"],
    "rk/3": ["-ts_type", "rk", "-ts_rk_type", "3"],
    "rk/3bs": ["-ts_type", "rk", "-ts_rk_type", "3bs"],
    "rk/4": ["-ts_type", "rk", "-ts_rk_type", "4"],
    "rk/5dp": ["-ts_type", "rk", "-ts_rk_type", "5dp"],
    "rk/8vr": ["-ts_type", "rk", "-ts_rk_type", "8vr"],
    "ssp/rks2": ["-ts_type", "ssp", "-ts_ssp_type", "rks2"],
    "ssp/rks3": ["-ts_type", "ssp", "-ts_ssp_type", "rks3"],
    "ssp/rk104": ["-ts_type", "ssp", "-ts_ssp_type", "rk104"],
    "euler": ["-ts_type", "euler"],
    "arkode/BS3(2)": ["-ts_type", "arkode"],
    "arkode/DP5(4)": ["-ts_type", "arkode", "-ts_arkode_erk_table", "ARKODE_DORMAND_PRINCE_7_4_5"],
    "arkode/SSPRK3": ["-ts_type", "arkode", "-ts_arkode_erk_table", "SSPRK3"],
    "arkode/RK4": ["-ts_type", "arkode", "-ts_arkode_erk_table", "RK4"],
}


def check_names(names, known):
    """Exits with a message naming the first of names that is not a key of known."""
    for name in names:
        if name not in known:
            sys.exit("unknown integrator %s; known: %s" % (name, ", ".join(known)))


def write_csv(path, rows):
    """Writes rows (dicts with the same keys) to path through a temporary name."""
    with open(path + ".tmp", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    os.replace(path + ".tmp", path)
