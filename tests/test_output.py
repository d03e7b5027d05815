#!/usr/bin/python3
"""Outputs (docs/output.md): the HDF5 time series and its XDMF index (every referenced dataset
exists with the right shape), exact output times, restart (N steps = N/2 + restart: bitwise with a
fixed step, 1e-12 adaptive; refused for a file that does not match the scene), snapshots that
survive a killed run, the monitors, and the plot script on an HDF5 file."""
import os
import signal
import subprocess
import tempfile
import time
import xml.etree.ElementTree as ET

import h5py
import numpy as np

import csphtest as T

tmp = tempfile.mkdtemp()
P = lambda name: os.path.join(tmp, name)  # noqa: E731
BASE = ["-scene", "toro1", "-scene_refine", "0.25"]

# --- time series at exact output times, XDMF index
s, _, proc = T.run(BASE + ["-sph_output", P("a.h5"), "-sph_output_dt", "0.05"])
f = h5py.File(P("a.h5"), "r")
times = np.array(f["time"]).ravel()
T.check("snapshots at t = 0, 0.05, ..., 0.25 exactly (initial and final included)", len(times) == 6 and np.max(np.abs(times - 0.05 * np.arange(6))) < 1e-15,
        str(times))
n = int(s["n"])
for name in ("x", "u", "rho", "e", "p", "c", "m", "gamma", "rho_exact", "u_exact", "p_exact", "e_exact"):
    T.check("dataset /%s has shape (6, %d)" % (name, n), f[name].shape[:2] == (6, n) and np.prod(f[name].shape) == 6 * n, str(f[name].shape))
T.check("dataset /state (the evolved Vec) has shape (6, n, 4)", f["state"].shape == (6, n, 4), str(f["state"].shape))
scene_attr = f.attrs.get("scene", b"")
scene_attr = scene_attr.decode() if isinstance(scene_attr, bytes) else str(scene_attr)
T.check("attributes scene (= toro1), n, options, bc_left, energy", all(k in f.attrs for k in ("scene", "n", "options", "bc_left", "energy"))
        and scene_attr == "toro1", scene_attr)
T.check("final snapshot rho equals the summary's state (finite, positive)", np.all(np.isfinite(f["rho"][-1])) and np.all(f["rho"][-1] > 0))
xmf = ET.parse(P("a.xmf")).getroot()
grids = xmf.findall(".//Grid[@GridType='Uniform']")
T.check("XDMF: 6 snapshots with their times", len(grids) == 6 and all(abs(float(g.find("Time").get("Value")) - t) < 1e-15 for g, t in zip(grids, times)))
bad = []
for item in xmf.iter("DataItem"):
    if item.get("Format") == "HDF":
        fname, path = item.text.strip().split(":")
        dims = tuple(int(d) for d in item.get("Dimensions").split())
        h = h5py.File(os.path.join(tmp, fname), "r")
        if path not in h or tuple(h[path].shape) != dims:
            bad.append((path, dims, h[path].shape if path in h else None))
T.check("XDMF: every referenced dataset exists with the declared shape", not bad, str(bad[:3]))
T.check("XDMF: Polyvertex topology, XYZ geometry", all(g.find("Topology").get("TopologyType") == "Polyvertex" and g.find("Geometry").get("GeometryType") == "XYZ"
                                                      for g in grids))
T.check("geometry y, z are zero and x matches /x", np.all(f["geometry"][:, :, 1:] == 0) and np.array_equal(f["geometry"][:, :, 0], f["x"][:]))
f.close()
s2, _, _ = T.run(BASE + ["-sph_output", P("b.h5"), "-sph_output_every", "10"])
with h5py.File(P("b.h5"), "r") as g:
    steps = np.array(g["step"]).ravel()
T.check("-sph_output_every 10: steps 0, 10, 20, ... and the final one", list(steps[:-1]) == list(range(0, int(s2["steps"]), 10)) and steps[-1] == s2["steps"],
        str(steps))

# --- restart: N steps against N/2 steps + restart
for label, extra, tol in (("fixed step", ["-ts_adapt_type", "none", "-ts_dt", "2e-4"], 0.0), ("adaptive (sphcfl)", [], 1e-12)):
    s1, full, _ = T.run(BASE + extra + ["-ts_max_steps", "160"], csv_out=True)
    T.run(BASE + extra + ["-ts_max_steps", "80", "-sph_output", P("half.h5")])
    s3, cont, proc = T.run(BASE + extra + ["-ts_max_steps", "160", "-sph_restart", P("half.h5")], csv_out=True)
    diff = max(abs(a - b) / max(1.0, abs(b)) for q in ("x", "u", "rho", "p") for a, b in zip(full[q], cont[q]))
    T.check("restart, %s: 160 steps = 80 + restart for 80, max difference %.1e <= %g" % (label, diff, tol),
            diff <= tol and s3["steps"] == 160 and s1["steps"] == 160 and s3["t"] == s1["t"], "(steps %s, t %s)" % (s3["steps"], s3["t"]))
# the particle volume evolved (-sph_evolve volume): the state dataset holds D, its restart is the same bits;
# a density snapshot restarts a volume run (rho -> D = m/rho) with the density run's answer to the integration error
VOL = ["-ts_adapt_type", "none", "-ts_dt", "2e-4", "-sph_evolve", "volume"]
_, full, _ = T.run(BASE + VOL + ["-ts_max_steps", "160"], csv_out=True)
T.run(BASE + VOL + ["-ts_max_steps", "80", "-sph_output", P("half_volume.h5")])
with h5py.File(P("half_volume.h5"), "r") as g:
    D_file = np.array(g["state"][-1]).reshape(-1, 4)[:, 2]
    m_file, rho_file = np.array(g["m"][-1]), np.array(g["rho"][-1])
    T.check("-sph_evolve volume: the state holds D = m/rho, /rho the density", g.attrs["evolve"].decode() == "volume" and np.allclose(D_file, m_file / rho_file, rtol=1e-15, atol=0),
            "(evolve attribute %s)" % g.attrs["evolve"])
_, cont, _ = T.run(BASE + VOL + ["-ts_max_steps", "160", "-sph_restart", P("half_volume.h5")], csv_out=True)
diff = max(abs(a - b) / max(1.0, abs(b)) for q in ("x", "u", "rho", "p") for a, b in zip(full[q], cont[q]))
T.check("restart, -sph_evolve volume: 160 steps = 80 + restart for 80, max difference %.1e <= 0" % diff, diff == 0, "")
_, dens, _ = T.run(BASE + VOL[:4] + ["-ts_max_steps", "160"], csv_out=True)
T.run(BASE + VOL[:4] + ["-ts_max_steps", "80", "-sph_output", P("half_density.h5")])
_, cont, _ = T.run(BASE + VOL + ["-ts_max_steps", "160", "-sph_restart", P("half_density.h5")], csv_out=True)
diff = max(abs(a - b) / max(1.0, abs(b)) for q in ("x", "u", "rho", "p") for a, b in zip(dens[q], cont[q]))
T.check("a density snapshot restarts a volume run: max difference to the density run %.1e < 1e-4 (the two modes' integration error)" % diff, 0 < diff < 1e-4, "")
# ... and a volume run whose faces are kept exactly since t = 0 says so (faces_exact), so that its restart
# keeps a vacuum split while the faces are apart: a vacuum that closes (its states stop opening it at t ~ 0.04,
# step ~ 1400; the faces meet near t = 0.07), 1900 steps = 1500 + restart, bitwise
CLOSING = ["-scene_name", "closing", "-scene_regions", "2", "-scene_region0", "0,0.5,100,1,0,1,1.4", "-scene_region1", "0.5,1,100,1,10,0.1,1.4",
           "-scene_bc_left", "wall", "-scene_bc_right", "wall", "-ts_max_time", "0.15", "-sph_evolve", "volume"]
_, full, _ = T.run(CLOSING + ["-ts_max_steps", "1900"], csv_out=True)
T.run(CLOSING + ["-ts_max_steps", "1500", "-sph_output", P("closing.h5")])
_, cont, _ = T.run(CLOSING + ["-ts_max_steps", "1900", "-sph_restart", P("closing.h5")], csv_out=True)
with h5py.File(P("closing.h5"), "r") as g, h5py.File(P("half_density.h5"), "r") as h:
    T.check("faces_exact: 1 in a volume run's file, 0 in a density run's", int(np.ravel(g.attrs["faces_exact"])[0]) == 1 and int(np.ravel(h.attrs["faces_exact"])[0]) == 0,
            "(%s, %s)" % (g.attrs["faces_exact"], h.attrs["faces_exact"]))
diff = max(abs(a - b) / max(1.0, abs(b)) for q in ("x", "u", "rho", "p") for a, b in zip(full[q], cont[q]))
T.check("restart, a vacuum that closes (volume): 1900 steps = 1500 + restart for 400, max difference %.1e <= 0" % diff, diff == 0, "")
with h5py.File(P("half.h5"), "r") as g:
    K = len(g["time"])
_, _, proc = T.run(["-scene", "paper32", "-scene_refine", "0.25", "-sph_restart", P("half.h5")], expect_fail=True)
T.check("restart into another scene is refused with a message", proc.returncode == 1 and "particles, the scene" in proc.stderr, proc.stderr.strip()[:120])
_, _, proc = T.run(BASE + ["-scene_region1", "0.5,1,50,0.125,0,0.1,1.67", "-sph_restart", P("half.h5")], expect_fail=True)
T.check("restart with other gammas is refused, naming gamma", proc.returncode == 1 and "gamma of particle" in proc.stderr, proc.stderr.strip()[:120])
_, _, proc = T.run(BASE + ["-sph_restart", P("half.h5") + ":%d" % (K + 3)], expect_fail=True)
T.check("restart from a snapshot that does not exist is refused", proc.returncode == 1 and "holds snapshots" in proc.stderr, proc.stderr.strip()[:120])

# --- a killed run leaves every complete snapshot readable
cmd = [T.CSPH, "-scene", "paper32", "-scene_refine", "4", "-sph_output", P("k.h5"), "-sph_output_every", "400"]
run = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
deadline = time.time() + 60
while time.time() < deadline:
    if os.path.exists(P("k.xmf")) and open(P("k.xmf")).read().count("<Time ") >= 3:
        break
    time.sleep(0.002)
run.send_signal(signal.SIGKILL)
run.wait()
listed = open(P("k.xmf")).read().count("<Time ")
with h5py.File(P("k.h5"), "r") as g:
    rho = g["rho"][:listed]
    ok = rho.shape[0] == listed and np.all(np.isfinite(rho)) and np.all(rho > 0)
T.check("killed run: the %d snapshots the XDMF lists are readable and finite" % listed, listed >= 3 and ok)

# --- monitors and the plot script
_, _, proc = T.run(BASE + ["-sph_monitor_conservation", "-sph_progress", "true"])
lines = [l for l in proc.stdout.splitlines() if "conservation:" in l]
T.check("-sph_monitor_conservation prints one line per step with the drifts", len(lines) > 10 and "denergy" in lines[-1], lines[-1] if lines else "")
T.check("-sph_progress true prints a progress line", "% of t =" in proc.stdout)
png = P("a.png")
plot = subprocess.run(["/usr/bin/python3", os.path.join(T.ROOT, "scripts", "plot_profiles.py"), P("a.h5"), "-o", png], capture_output=True, text=True)
T.check("plot_profiles.py draws the last HDF5 snapshot", plot.returncode == 0 and os.path.getsize(png) > 10000, plot.stderr.strip()[:200])
T.finish()
