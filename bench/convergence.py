"""What the convergence benches share (bench/settling_stokes_confinement,
bench/settling_stokes_time_step): the observed order of three values on
meshes (or time steps) that halve, the Richardson limit, and a value between
two meshes on the power law through them. Imported by the bench scripts,
whose directory Python puts first on the module path."""
import math


def observed_order(U1, U2, U3):
    """log2 of the ratio of successive differences of three values at halving h or dt;
    nan where they do not converge monotonically."""
    if (U1 - U2) * (U2 - U3) <= 0:
        return math.nan
    return math.log((U1 - U2) / (U2 - U3)) / math.log(2)


def richardson(U2, U3, order):
    """The limit from the two finest values (U3 at half the step of U2) at the given order."""
    return U3 + (U3 - U2) / (2**order - 1)


def power_law_at(x, x1, e1, x2, e2):
    """e(x) on the power law e = C x^p through (x1, e1) and (x2, e2); nan if e1 and e2 differ in sign."""
    return e1 * (e2 / e1) ** (math.log(x / x1) / math.log(x2 / x1)) if e1 * e2 > 0 else math.nan
