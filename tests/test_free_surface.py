#!/usr/bin/python3
"""The paper's free-surface claim (its Fig. 1) on paper31-mbar: the density and pressure error at the
free ends (max |error| over the 20 end particles at each end) is smaller with -sph_scheme paper
(CSPM + vacuum partner) than with -sph_scheme contact (the original algorithm); the default scheme
is reported beside them (docs/method.md)."""
import csphtest as T


def end_errors(cols):
    out = {}
    for q in ("rho", "p"):
        err = [abs(a - b) for a, b in zip(cols[q], cols[q + "_exact"])]
        out[q] = max(err[:20] + err[-20:])
    return out


errors = {}
for scheme in ("paper", "contact", "consistent"):
    _, cols, _ = T.run(["-scene", "paper31-mbar", "-sph_scheme", scheme], csv_out=True)
    errors[scheme] = end_errors(cols)
    print("paper31-mbar, scheme %-10s: max end error rho %.4f, p %.4f" % (scheme, errors[scheme]["rho"], errors[scheme]["p"]))
for q in ("rho", "p"):
    T.check("free-end %s error: paper (%.4f) < contact (%.4f)" % (q, errors["paper"][q], errors["contact"][q]), errors["paper"][q] < errors["contact"][q])
    T.check("free-end %s error: consistent (%.4f) < contact (%.4f)" % (q, errors["consistent"][q], errors["contact"][q]),
            errors["consistent"][q] < errors["contact"][q])
T.finish()
