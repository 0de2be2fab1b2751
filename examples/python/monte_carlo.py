"""monte_carlo: a dispersion study of pfam-sim's parafoil, batch-integrated with numpy.

N trajectories of the vehicle of pfam-sim (src/programs/pfam_sim.c): the paper's
arched wing with the Snowflake aerodynamic coefficients at the canopy, a
payload a quarter chord below the confluence point, the real mass built from
the fabric, the payload and the enclosed air (enclosed_air_matrix()), the
Barrows apparent mass (arched_terms(), matrix()) about the centre of the
real mass, the steady Munk moment omitted, and a step of asymmetric brake at
--brake-time. Each trajectory draws, from its own random stream, a steady
wind (a mean and a sigma per axis, earth axes north, east, down), the payload
and canopy masses, and the geometry: span, chord, thickness and arc
half-angle, with R from the span rule b = 2 R sin(Theta) + t
(Canopy.from_span_angle). Every draw is normal: value = mean + sigma z.

All N states (position, attitude quaternion, v, omega) are integrated
together by a fixed-step RK4, a few batch calls (accelerations() on every
state at each stage) and array arithmetic per step; A_real and A_app are
built once per trajectory. The brake is held constant over each step, and
the step that contains --brake-time is split there (as in pfam-sim): the
roll acceleration at the brake step is the response to the brake alone,
from the state at that time. A trajectory ends on the ground (its landing
point interpolated within the step) or at --duration.

With every sigma 0 and N = 1 it is pfam-sim's Barrows run
(tests/examples/python/test_monte_carlo.py checks the turn rate at 40 s and the roll
acceleration at the brake step against pfam-sim).

Trajectory i's draws come from numpy's SeedSequence(seed, spawn_key=(i,)),
and every step is element by element, so the results are the same, bit for
bit, whatever --batch and with or without --dask (a Dask cluster, from
dask.distributed: a LocalCluster of one process per core, or a scheduler
address). Bit for bit holds between machines with the same numpy build and
CPU features; numpy's vectorised transcendental functions may round
differently elsewhere.

Run, with the package installed as the README says (a venv v):
  v/bin/python examples/python/monte_carlo.py --n 1000 --seed 1
  v/bin/python examples/python/monte_carlo.py --n 10000 --dask
  v/bin/python examples/python/monte_carlo.py --n 10000 --dask tcp://host:8786

Outputs: a CSV, one row per trajectory (its draws, then its landing point or
final state), and an SVG of the landing points (a PNG too with --png, where
matplotlib is importable). Exit status: 0 success, 1 a value out of range
(named), a trajectory the library refuses (named, with the canopy member at
fault) or an output error, 2 a usage error.
"""

import argparse
import dataclasses
import math
import os
import stat
import sys
import tempfile
import time

import numpy as np

import parafoil_am as pfam

PROG = "monte_carlo"
G0 = 9.80665
DEG = 180.0 / math.pi

# Snowflake ADS coefficients, as pfam-sim (see src/programs/pfam_sim.c for the source)
CL0, CLa, CD0, CDa2, CYb = 0.091, 0.90, 0.25, 0.12, -0.23
Clb, Clp, Clr, Clda = -0.036, -0.84, -0.082, -0.0035
Cm0, Cma, Cmq = 0.35, -0.72, -1.49
Cnb, Cnp, Cnr, Cnda = -0.0015, -0.082, -0.27, 0.0115

# pfam-sim's initial state: 9 m/s through the air at 0.45 rad angle of attack, level
V0, ALPHA0 = 9.0, 0.45

# The dispersed inputs, in the order of each trajectory's draws: name, unit,
# the option of its mean, the option of its sigma
DRAWS = (
    ("wind_n", "mps"), ("wind_e", "mps"), ("wind_d", "mps"),
    ("payload_mass", "kg"), ("canopy_mass", "kg"),
    ("span", "m"), ("chord", "m"), ("thickness", "m"), ("half_angle", "rad"),
)
NDRAW = len(DRAWS)

# The CSV's columns: the trajectory, its draws, the radius derived from them,
# and its outcome
OUTCOMES = (
    "arc_radius_m", "landed", "t_end_s", "north_m", "east_m", "altitude_m", "heading_deg",
    "bank_deg", "turn_rate_dps", "airspeed_mps", "sink_rate_mps", "pdot_brake_dps2",
)
COLUMNS = ("id",) + tuple(f"{n}_{u}" for n, u in DRAWS) + OUTCOMES


class StudyError(Exception):
    """A value the study cannot run with, or a trajectory the library
    refuses: the message names it. Exit status 1."""


# ---- the draws -------------------------------------------------------------

def draw(seed, ids, mean, sigma):
    """The dispersed inputs of trajectories ids: an (len(ids), NDRAW) array.
    Trajectory i draws NDRAW standard normals z from its own stream,
    SeedSequence(seed, spawn_key=(i,)) (the i-th child of SeedSequence(seed)),
    and gets mean + sigma z: the same values whatever the other ids."""
    z = np.empty((len(ids), NDRAW))
    for k, i in enumerate(ids):
        ss = np.random.SeedSequence(seed, spawn_key=(int(i),))
        z[k] = np.random.Generator(np.random.PCG64(ss)).standard_normal(NDRAW)
    return mean + sigma * z


# ---- the vehicle -------------------------------------------------------------

# a canopy's members, as PfamError.field names them
CANOPY_MEMBERS = {f.name for f in dataclasses.fields(pfam.Canopy)}


def _refused(e, ids, what):
    """The message for a PfamError of a batch over the trajectories ids: the
    trajectory (from .index) and the canopy member at fault (.field)."""
    who = ("a trajectory" if e.index is None or len(e.index) == 0
           else f"trajectory {int(ids[e.index[0]])}")
    if e.field in CANOPY_MEMBERS:  # else the field is an argument: rho, J_cg, ...
        return (f"{who}: the dispersed canopy's {e.field} is outside the model's domain: "
                f"{e.detail or e.field} ({e.function}: {e.name})")
    return f"{who}: {what}: {e.function}: {e.name}: {e.detail or e.message}"


def build(inputs, ids, rho):
    """The vehicles of pfam-sim's build(), one per row of inputs: a dict of
    arrays over the trajectories (A_real and A_app (n, 6, 6) about O, the
    centre of the real mass; the lever arms of the solid mass and of the
    canopy from O, along z; the reference area and lengths). Raises
    StudyError naming the trajectory and the canopy member the library
    refuses."""
    m_f, m_p = inputs[:, 4], inputs[:, 3]
    for name, m in (("payload_mass", m_p), ("canopy_mass", m_f)):
        bad = np.flatnonzero(~(m > 0.0) | ~np.isfinite(m))
        if bad.size:
            k = bad[0]
            raise StudyError(f"trajectory {int(ids[k])}: {name} = {m[k]!r} kg is not positive "
                             "(lower its sigma)")
    try:
        canopy = pfam.Canopy.from_span_angle(inputs[:, 5], inputs[:, 6], inputs[:, 7],
                                             inputs[:, 8])
        terms = pfam.arched_terms(canopy)
    except pfam.PfamError as e:
        raise StudyError(_refused(e, ids, "the dispersed canopy is refused")) from None
    n = len(ids)
    th, R, c = canopy.arc_half_angle, canopy.arc_radius, canopy.chord
    m_s = m_f + m_p
    z_can = -R * np.sin(th) / th  # the arc's centroid, z down (Theta > 0 here)
    z_pay = 0.25 * c  # the payload, a 0.3 m cube just below c
    z_s = (m_f * z_can + m_p * z_pay) / m_s  # the solid's centroid
    df, dp = z_can - z_s, z_pay - z_s
    # the fabric: second moments of the arc about its centroid
    zbar = R * np.sin(th) / th
    y2 = R * R * (0.5 - np.sin(2.0 * th) / (4.0 * th))
    z2 = R * R * (0.5 + np.sin(2.0 * th) / (4.0 * th)) - zbar * zbar
    J = np.zeros((n, 3, 3))
    J[:, 0, 0] = m_f * (y2 + z2 + df * df) + m_p * (0.09 / 6.0 + dp * dp)
    J[:, 1, 1] = m_f * (c * c / 12.0 + z2 + df * df) + m_p * (0.09 / 6.0 + dp * dp)
    J[:, 2, 2] = m_f * (c * c / 12.0 + y2) + m_p * 0.09 / 6.0
    r = np.zeros((n, 3))
    r[:, 2] = z_s
    try:
        A_c = pfam.rigid_matrix(m_s, r, J) + pfam.enclosed_air_matrix(canopy, rho)
        z_cg = A_c[:, 0, 4] / A_c[:, 0, 0]  # O, the centre of the real mass
        r[:, 2] = z_cg
        A_real = pfam.translate(A_c, r)
        A_app = pfam.matrix(terms, rho, r)  # the apparent mass about O
        A_unit = pfam.matrix(terms, 1.0, r)
    except pfam.PfamError as e:
        raise StudyError(_refused(e, ids, "the dispersed vehicle is refused")) from None
    # an entry that matters (above 1e-6 of the largest diagonal entry of its
    # block at unit density) below the normal range at rho: the trajectory
    # would fly with no apparent mass (pfam-sim and pfam-panel refuse it)
    du, da = np.diagonal(A_unit, axis1=1, axis2=2), np.diagonal(A_app, axis1=1, axis2=2)
    big = np.concatenate([np.repeat(du[:, :3].max(axis=1, keepdims=True), 3, axis=1),
                          np.repeat(du[:, 3:].max(axis=1, keepdims=True), 3, axis=1)], axis=1)
    low = np.argwhere((du > 1e-6 * big) & ~(np.abs(da) >= sys.float_info.min))
    if low.size:
        k, i = low[0]
        raise StudyError(f"trajectory {int(ids[k])}: the apparent mass underflows at density "
                         f"{rho!r}: its entry ({i + 1}, {i + 1}) is {da[k, i]!r}, below the "
                         "normal range of double precision")
    span = canopy.span
    return {"A_real": A_real, "A_app": A_app, "R": R, "b": span, "c": c,
            "S": span * c, "m_solid": m_s, "rs": z_s - z_cg, "ra": z_can - z_cg,
            "wind": np.ascontiguousarray(inputs[:, 0:3].T)}


# ---- the dynamics --------------------------------------------------------------
# A state is a (13, n) array, one row per component: position north, east,
# down; the quaternion body to earth (w, x, y, z); v and omega in body axes.

def dcm(q):
    """The rows of the body-to-earth rotation matrix of the quaternions q (4, n):
    R[i][j] as arrays (pfam-sim's quat_dcm)."""
    w, x, y, z = q
    return ((1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)),
            (2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)),
            (2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)))


def loads(veh, rho, da, x, R):
    """pfam-sim's loads(): the external force and moment about O (body axes,
    (3, n) each), the body-axis wind (3, n), and the airspeed at the canopy.
    da is the asymmetric brake (a number: all trajectories share the time)."""
    v0, v1, v2, w0, w1, w2 = x[7], x[8], x[9], x[10], x[11], x[12]
    wn = veh["wind"]
    ra, S, b, c = veh["ra"], veh["S"], veh["b"], veh["c"]
    wind_b = np.empty((3, x.shape[1]))
    for i in range(3):  # earth to body, R^T
        wind_b[i] = R[0][i] * wn[0] + R[1][i] * wn[1] + R[2][i] * wn[2]
    # the airspeed at the canopy: v + omega x r_aero - wind, r_aero = (0, 0, ra)
    va0 = v0 + w1 * ra - wind_b[0]
    va1 = v1 - w0 * ra - wind_b[1]
    va2 = v2 - wind_b[2]
    V = np.sqrt(va0 * va0 + va1 * va1 + va2 * va2)
    a = np.arctan2(va2, va0)
    bta = np.arcsin(va1 / V)
    qS = 0.5 * rho * V * V * S
    CL = CL0 + CLa * a
    CD = CD0 + CDa2 * a * a
    dv = qS * CD / V
    f = np.empty((3, x.shape[1]))
    qL = qS * CL
    f[0] = -dv * va0 + qL * np.sin(a)
    f[1] = -dv * va1 + qS * (CYb * bta)
    f[2] = -dv * va2 - qL * np.cos(a)
    h = 0.5 / V
    ph, qh, rh = w0 * b * h, w1 * c * h, w2 * b * h
    g = np.empty((3, x.shape[1]))
    qSb = qS * b
    g[0] = qSb * (Clb * bta + Clp * ph + Clr * rh + Clda * da)
    g[1] = qS * c * (Cm0 + Cma * a + Cmq * qh)
    g[2] = qSb * (Cnb * bta + Cnp * ph + Cnr * rh + Cnda * da)
    # the aerodynamic force moved from the canopy to O, and gravity on the
    # solid mass at its own centre: r x F with r = (0, 0, z)
    mg = veh["m_solid"] * G0
    fg0, fg1, fg2 = mg * R[2][0], mg * R[2][1], mg * R[2][2]
    rs = veh["rs"]
    g[0] -= ra * f[1] + rs * fg1
    g[1] += ra * f[0] + rs * fg0
    f[0] += fg0
    f[1] += fg1
    f[2] += fg2
    return f, g, wind_b, V


def deriv(veh, rho, da, x, ids):
    """dx/dt of the states x (13, n), pfam-sim's deriv(): the accelerations
    from the library (Eq. 69 with wind, the Munk moment omitted)."""
    q = x[3:7]
    R = dcm(q)
    f, g, wind_b, _ = loads(veh, rho, da, x, R)
    dx = np.empty_like(x)
    v0, v1, v2 = x[7], x[8], x[9]
    for i in range(3):
        dx[i] = R[i][0] * v0 + R[i][1] * v1 + R[i][2] * v2
    q0, q1, q2, q3 = q
    w0, w1, w2 = x[10], x[11], x[12]
    dx[3] = -0.5 * (q1 * w0 + q2 * w1 + q3 * w2)
    dx[4] = 0.5 * (q0 * w0 + q2 * w2 - q3 * w1)
    dx[5] = 0.5 * (q0 * w1 + q3 * w0 - q1 * w2)
    dx[6] = 0.5 * (q0 * w2 + q1 * w1 - q2 * w0)
    try:
        dv, dw = pfam.accelerations(veh["A_real"], veh["A_app"], x[7:10].T, x[10:13].T,
                                    wind_b.T, f.T, g.T, omit_munk=True)
    except pfam.PfamError as e:
        raise StudyError(_refused(e, ids, "the vehicle left the model's domain")) from None
    dx[7:10] = dv.T
    dx[10:13] = dw.T
    return dx


def initial_state(veh):
    """pfam-sim's start: level, heading north, 9 m/s at 0.45 rad through the
    air (the inertial velocity adds the wind), at the origin."""
    n = veh["b"].shape[0]
    x = np.zeros((13, n))
    x[3] = 1.0
    x[7] = V0 * math.cos(ALPHA0) + veh["wind"][0]
    x[8] = veh["wind"][1]
    x[9] = V0 * math.sin(ALPHA0) + veh["wind"][2]
    return x


def outcome(veh, rho, x):
    """Heading, bank, turn rate [deg, deg/s], airspeed and sink rate [m/s]
    of the states x (pfam-sim's euler() and its turn rate, d(psi)/dt)."""
    R = dcm(x[3:7])
    phi = np.arctan2(R[2][1], R[2][2])
    th = -np.arcsin(np.clip(R[2][0], -1.0, 1.0))
    psi = np.arctan2(R[1][0], R[0][0])
    turn = (x[11] * np.sin(phi) + x[12] * np.cos(phi)) / np.cos(th) * DEG
    _, _, _, V = loads(veh, rho, 0.0, x, R)
    sink = R[2][0] * x[7] + R[2][1] * x[8] + R[2][2] * x[9]
    return psi * DEG, phi * DEG, turn, V, sink


def _take(veh, keep):
    """The vehicles of the trajectories keep (indices) only."""
    return {k: (v[:, keep] if k == "wind" else v[keep]) for k, v in veh.items()}


def run_chunk(ids, inputs, sc):
    """Flies the trajectories ids (their draws inputs) to the ground or to
    sc["duration"]: a dict of the CSV's outcome columns, arrays over ids.
    Every operation is element by element, so a trajectory's results do not
    depend on which others share its chunk."""
    ids = np.asarray(ids)
    n = len(ids)
    rho, h0, duration, alt0 = sc["density"], sc["step"], sc["duration"], sc["altitude"]
    brake, brake_time = sc["brake"], sc["brake_time"]
    veh_all = veh = build(inputs, ids, rho)
    out = {k: np.zeros(n) for k in OUTCOMES}
    out["arc_radius_m"] = veh["R"].copy()
    out["pdot_brake_dps2"][:] = np.nan
    final = np.zeros((13, n))
    x = initial_state(veh)
    x[2] = -alt0
    live = np.arange(n)  # the trajectories of x, veh: indices into ids
    # pfam-sim's step_count() and time_at(): the last step ends on the duration
    steps = max(1, int(math.ceil(duration / h0 - 1e-9)))

    def time_at(k):
        return duration if k >= steps else k * h0

    seen_brake = False

    def at_brake(x, cur):
        # the roll acceleration at the brake step: the brake on, from the
        # state at the brake time (pfam-sim's at_step())
        d = deriv(veh, rho, brake, x, cur)
        out["pdot_brake_dps2"][live] = d[10] * DEG

    with np.errstate(all="ignore"):
        for k in range(steps):
            t0, t1 = time_at(k), time_at(k + 1)
            # the brake is held over each RK4 step, and the step that
            # contains the brake time is split there (pfam-sim's advance()):
            # no stage before the step sees the brake
            if t0 < brake_time < t1:
                parts = ((t0, brake_time, 0.0), (brake_time, t1, brake))
            else:
                parts = ((t0, t1, brake if t0 >= brake_time else 0.0),)
            for t, te, da in parts:
                h = te - t
                cur = ids[live]
                if not seen_brake and t >= brake_time:
                    seen_brake = True
                    at_brake(x, cur)
                k1 = deriv(veh, rho, da, x, cur)
                k2 = deriv(veh, rho, da, x + 0.5 * h * k1, cur)
                k3 = deriv(veh, rho, da, x + 0.5 * h * k2, cur)
                k4 = deriv(veh, rho, da, x + h * k3, cur)
                xn = x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
                q = xn[3:7]
                q /= np.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
                down = np.flatnonzero(xn[2] >= 0.0)  # on or below the ground
                if down.size:
                    j = live[down]
                    a0, a1 = -x[2, down], -xn[2, down]
                    s = a0 / (a0 - a1)  # where the step crosses the ground
                    out["landed"][j] = 1.0
                    out["t_end_s"][j] = t + s * h
                    out["north_m"][j] = x[0, down] + s * (xn[0, down] - x[0, down])
                    out["east_m"][j] = x[1, down] + s * (xn[1, down] - x[1, down])
                    final[:, j] = xn[:, down]
                    keep = np.flatnonzero(xn[2] < 0.0)
                    live = live[keep]
                    xn = xn[:, keep]
                    veh = _take(veh, keep)
                x = xn
                if live.size == 0:
                    break
            if live.size == 0:
                break
        if live.size and not seen_brake and duration >= brake_time:
            at_brake(x, ids[live])  # the brake steps in at the end
        if live.size:  # in the air at the end of the run
            out["t_end_s"][live] = duration
            out["north_m"][live] = x[0]
            out["east_m"][live] = x[1]
            final[:, live] = x
        psi, phi, turn, V, sink = outcome(veh_all, rho, final)
    out["altitude_m"] = np.where(out["landed"] == 0.0, -final[2], 0.0)
    out["heading_deg"], out["bank_deg"], out["turn_rate_dps"] = psi, phi, turn
    out["airspeed_mps"], out["sink_rate_mps"] = V, sink
    for name, col in out.items():
        bad = np.flatnonzero(~np.isfinite(col))
        if name == "pdot_brake_dps2":
            bad = bad[~np.isnan(col[bad])]  # nan: the brake time was never reached
        if bad.size:
            raise StudyError(f"trajectory {int(ids[bad[0]])}: {name} = {col[bad[0]]!r} "
                             "(the vehicle left the model's domain)")
    return out


def _malloc_for_arrays():
    """Dask's nanny starts its workers with MALLOC_TRIM_THRESHOLD_=65536 (to
    give memory back to the system), which turns off glibc's adaptive
    thresholds: every array of the step is then mapped and unmapped, or the
    heap trimmed, again and again, and a chunk runs 9 times slower (0.82 s
    against 7.4 s for 2500 trajectories over 1 s). Where that variable is
    set, this process gets the thresholds glibc adapts up to (mmap 32 MiB,
    trim twice that) through mallopt(). Elsewhere, or without glibc,
    nothing changes."""
    if "MALLOC_TRIM_THRESHOLD_" not in os.environ or not sys.platform.startswith("linux"):
        return
    try:
        import ctypes
        libc = ctypes.CDLL(None)
        M_TRIM_THRESHOLD, M_MMAP_THRESHOLD = -1, -3
        libc.mallopt(M_MMAP_THRESHOLD, 32 << 20)
        libc.mallopt(M_TRIM_THRESHOLD, 64 << 20)
    except (OSError, AttributeError):
        pass


def task(ids, inputs, sc):
    """run_chunk() for a worker: the outcome, or {"error": message} (a
    StudyError's class does not survive the trip back from a Dask worker)."""
    _malloc_for_arrays()
    try:
        return run_chunk(ids, inputs, sc)
    except StudyError as e:
        return {"error": str(e)}


# ---- the study -------------------------------------------------------------------

def chunks(n, batch):
    """The trajectory ids of each chunk: fixed, whatever runs them."""
    return [np.arange(a, min(n, a + batch)) for a in range(0, n, batch)]


def run_local(parts, sc, progress):
    return [progress(task(ids, inp, sc)) for ids, inp in parts]


def run_dask(address, workers, parts, sc, progress):
    """The chunks as tasks on a Dask cluster: a LocalCluster of `workers`
    processes of one thread each, or the scheduler at address. The results
    come back in chunk order."""
    try:
        import logging

        import dask
        from dask.distributed import Client, LocalCluster
    except ImportError as e:
        raise StudyError(f"--dask needs dask.distributed ({e}; Debian: apt-get install "
                         "python3-distributed)") from None
    try:
        import cloudpickle  # the workers get this module's functions by value
        if __name__ != "__main__":
            cloudpickle.register_pickle_by_value(sys.modules[__name__])
    except (ImportError, AttributeError, ValueError):
        pass
    cluster = None
    t0 = time.perf_counter()
    try:
        if address:
            client = Client(address, timeout="20s")
        else:
            # the workers' environment without MALLOC_TRIM_THRESHOLD_ (see
            # _malloc_for_arrays), and no dashboard
            environ = dict(dask.config.get("distributed.nanny.pre-spawn-environ", {}))
            environ.pop("MALLOC_TRIM_THRESHOLD_", None)
            with dask.config.set({"distributed.nanny.pre-spawn-environ": environ}):
                cluster = LocalCluster(n_workers=workers, threads_per_worker=1,
                                       processes=True, dashboard_address=None,
                                       silence_logs=logging.ERROR)
            client = Client(cluster)
    except (OSError, TimeoutError, ValueError) as e:
        raise StudyError(f"--dask {address or '(a LocalCluster)'}: cannot reach the cluster: "
                         f"{e}") from None
    try:
        started = time.perf_counter() - t0
        futures = [client.submit(task, ids, inp, sc, pure=False) for ids, inp in parts]
        return [progress(f.result()) for f in futures], started
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def landing_stats(res):
    """Mean, standard deviations and CEP (median miss from the mean point)
    of the landing points, or of the final points where none landed."""
    landed = res["landed"] == 1.0
    sel = landed if landed.any() else np.ones_like(landed)
    n, e = res["north_m"][sel], res["east_m"][sel]
    mn, me = float(np.mean(n)), float(np.mean(e))
    miss = np.hypot(n - mn, e - me)
    return {"landed": int(landed.sum()), "points": int(sel.sum()), "north": mn, "east": me,
            "sd_north": float(np.std(n)), "sd_east": float(np.std(e)),
            "cep": float(np.median(miss)), "max_miss": float(np.max(miss))}


# ---- outputs ---------------------------------------------------------------------

def _r(v):
    """A number as it round-trips, the same in every locale: repr of a float,
    without a trailing .0; empty for nan (the brake step never reached)."""
    v = float(v)
    if math.isnan(v):
        return ""
    text = repr(v)
    return text[:-2] if text.endswith(".0") else text


def csv_text(inputs, res):
    lines = [",".join(COLUMNS)]
    cols = [inputs[:, k] for k in range(NDRAW)] + [res[k] for k in OUTCOMES]
    for i in range(inputs.shape[0]):
        row = [str(i)] + [_r(c[i]) for c in cols]
        row[COLUMNS.index("landed")] = str(int(res["landed"][i]))
        lines.append(",".join(row))
    return "\n".join(lines) + "\n"


def _ticks(lo, hi, want=6):
    """About `want` round tick values in [lo, hi]."""
    span = hi - lo
    raw = span / want
    mag = 10.0 ** math.floor(math.log10(raw))
    step = next(m * mag for m in (1, 2, 2.5, 5, 10) if m * mag >= raw)
    first = math.ceil(lo / step) * step
    return [first + k * step for k in range(int(math.floor((hi - first) / step + 1e-9)) + 1)]


def svg_text(res, stats, title):
    """The landing points, east to the right and north up at one scale, with
    the mean point and the CEP circle: an SVG with no dependencies."""
    landed = res["landed"] == 1.0
    sel = landed if landed.any() else np.ones_like(landed)
    n, e = res["north_m"][sel], res["east_m"][sel]
    W, H, L, T, P = 640.0, 640.0, 70.0, 60.0, 30.0  # size, left and top margins, padding
    side = min(W - L - P, H - T - 50.0)
    half = 0.5 * max(float(np.ptp(n)), float(np.ptp(e)), 2.0 * stats["cep"], 1.0) * 1.08
    cn, ce = 0.5 * (float(n.min()) + float(n.max())), 0.5 * (float(e.min()) + float(e.max()))
    k = side / (2.0 * half)

    def px(east):
        return L + (east - (ce - half)) * k

    def py(north):
        return T + ((cn + half) - north) * k

    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W:.0f}" height="{H:.0f}" '
           f'viewBox="0 0 {W:.0f} {H:.0f}" font-family="sans-serif" font-size="12">',
           f'<rect width="{W:.0f}" height="{H:.0f}" fill="white"/>',
           f'<text x="{W / 2:.1f}" y="22" text-anchor="middle" font-size="14">{title[0]}</text>',
           f'<text x="{W / 2:.1f}" y="40" text-anchor="middle">{title[1]}</text>',
           f'<rect x="{L:.1f}" y="{T:.1f}" width="{side:.1f}" height="{side:.1f}" fill="none" '
           'stroke="black"/>']
    for v in _ticks(ce - half, ce + half):
        out.append(f'<line x1="{px(v):.1f}" y1="{T:.1f}" x2="{px(v):.1f}" y2="{T + side:.1f}" '
                   'stroke="#ddd"/>')
        out.append(f'<text x="{px(v):.1f}" y="{T + side + 16:.1f}" '
                   f'text-anchor="middle">{v:g}</text>')
    for v in _ticks(cn - half, cn + half):
        out.append(f'<line x1="{L:.1f}" y1="{py(v):.1f}" x2="{L + side:.1f}" y2="{py(v):.1f}" '
                   'stroke="#ddd"/>')
        out.append(f'<text x="{L - 6:.1f}" y="{py(v) + 4:.1f}" text-anchor="end">{v:g}</text>')
    out.append(f'<text x="{L + side / 2:.1f}" y="{T + side + 36:.1f}" '
               'text-anchor="middle">east [m]</text>')
    out.append(f'<text x="18" y="{T + side / 2:.1f}" text-anchor="middle" '
               f'transform="rotate(-90 18 {T + side / 2:.1f})">north [m]</text>')
    r = 1.5 if len(n) > 2000 else 2.5
    out.append('<g fill="#1f77b4" fill-opacity="0.5">')
    out.extend(f'<circle cx="{px(b):.2f}" cy="{py(a):.2f}" r="{r}"/>' for a, b in zip(n, e))
    out.append('</g>')
    if abs(0.0 - ce) <= half and abs(0.0 - cn) <= half:  # the release point
        out.append(f'<path d="M{px(0.0):.2f},{py(0.0) - 7:.2f}l6,11h-12z" fill="black"/>')
        out.append(f'<text x="{px(0.0) + 9:.2f}" y="{py(0.0) + 4:.2f}">release</text>')
    mx, my = px(stats["east"]), py(stats["north"])
    out.append(f'<circle cx="{mx:.2f}" cy="{my:.2f}" r="{stats["cep"] * k:.2f}" fill="none" '
               'stroke="#d62728" stroke-width="1.5"/>')
    out.append(f'<path d="M{mx - 6:.2f},{my:.2f}h12M{mx:.2f},{my - 6:.2f}v12" '
               'stroke="#d62728" stroke-width="2"/>')
    out.append(f'<text x="{L + 8:.1f}" y="{T + 16:.1f}" fill="#d62728">+ mean point; circle: '
               f'CEP {stats["cep"]:.3g} m (half the points inside)</text>')
    out.append('</svg>')
    return "\n".join(out) + "\n"


def png_write(path, res, stats, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    landed = res["landed"] == 1.0
    sel = landed if landed.any() else np.ones_like(landed)
    fig, ax = plt.subplots(figsize=(6.4, 6.4))
    ax.scatter(res["east_m"][sel], res["north_m"][sel], s=4, alpha=0.5)
    ax.add_patch(plt.Circle((stats["east"], stats["north"]), stats["cep"], fill=False,
                            color="#d62728"))
    ax.plot([stats["east"]], [stats["north"]], "+", color="#d62728", ms=12)
    ax.set_aspect("equal")
    ax.set_xlabel("east [m]")
    ax.set_ylabel("north [m]")
    ax.set_title("\n".join(title), fontsize=10)
    fig.savefig(path, dpi=100, format="png")
    plt.close(fig)


def _in_place(path):
    """A target that is not a regular file (a device such as /dev/null, a
    FIFO, or a link such as /dev/stdout) is written in place: renaming a
    temporary over it would replace the device or the link with a file."""
    if os.path.islink(path):
        return True
    try:
        return not stat.S_ISREG(os.stat(path).st_mode)
    except FileNotFoundError:
        return False


def _identity(path):
    """Which file path is: its device and inode if it exists, else where it
    would be created (the real path, a dangling link followed), so that "x"
    and "./x" are one file before x exists as well as after; None when that
    cannot be told (writing it then fails on its own)."""
    try:
        st = os.stat(path)
        return ("inode", st.st_dev, st.st_ino)
    except FileNotFoundError:
        return ("new", os.path.realpath(path))
    except OSError:
        return None


def check_targets(paths):
    """Two targets that are one file: the second would replace the first
    (and "wrote" name both). StudyError naming both."""
    seen = []
    for path in paths:
        ident = _identity(path)
        for p, i in seen:
            if p == path:
                raise StudyError(f"cannot write {path}: given twice")
            if ident is not None and ident == i:
                raise StudyError(f"cannot write {path}: the same file as {p}")
        seen.append((path, ident))


def write_files(files):
    """Writes every (path, writer) or none: each to a temporary beside its
    path, then renamed into place once every file is whole (a device, FIFO
    or link is written in place before the renames). writer(f) writes to the text file f, or is
    called with a path (for matplotlib) when it has .takes_path. Two paths
    of one file are refused first (check_targets)."""
    check_targets([p for p, _ in files])
    done, path = [], None
    try:
        direct = [(p, w) for p, w in files if _in_place(p)]
        for path, writer in files:
            if (path, writer) in direct:
                continue
            d = os.path.dirname(os.path.abspath(path))
            fd, tmp = tempfile.mkstemp(prefix=os.path.basename(path) + ".tmp-", dir=d)
            done.append((tmp, path))
            if getattr(writer, "takes_path", False):
                os.close(fd)
                writer(tmp)
            else:
                with os.fdopen(fd, "w", encoding="ascii", newline="\n") as f:
                    writer(f)
            os.chmod(tmp, 0o666 & ~_umask())
        for path, writer in direct:
            if getattr(writer, "takes_path", False):
                writer(path)
            else:
                with open(path, "w", encoding="ascii", newline="\n") as f:
                    writer(f)
        for tmp, path in done:
            os.replace(tmp, path)
    except OSError as e:
        for tmp, _ in done:
            if os.path.exists(tmp):
                os.unlink(tmp)
        raise StudyError(f"cannot write {path}: {e.strerror or e}") from None


def _umask():
    m = os.umask(0)
    os.umask(m)
    return m


# ---- command line -------------------------------------------------------------------

def _vec3(text):
    try:
        v = [float(s) for s in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"want N,E,D, got '{text}'") from None
    if len(v) != 3:
        raise argparse.ArgumentTypeError(f"want N,E,D, got '{text}'")
    return v


def _once(base):
    """The argparse action base, refusing an option given twice: the
    second value would silently replace the first."""
    class Once(base):
        def __call__(self, parser, namespace, values, option_string=None):
            first = parser.given.get(self.dest)
            if first is not None:
                parser.error(f"{option_string} given twice" if first == option_string
                             else f"{option_string} given twice (as {first} before)")
            parser.given[self.dest] = option_string
            super().__call__(parser, namespace, values, option_string)
    return Once


class Parser(argparse.ArgumentParser):
    """argparse with a usage error in one line, "monte_carlo: REASON; see
    --help" (the reason names the option), and an option given twice
    refused."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.given = {}
        self.register("action", None, _once(argparse._StoreAction))
        self.register("action", "store", _once(argparse._StoreAction))
        self.register("action", "store_true", _once(argparse._StoreTrueAction))

    def parse_args(self, args=None, namespace=None):
        self.given = {}
        return super().parse_args(args, namespace)

    def error(self, message):
        self.exit(2, f"{self.prog}: {message}; see --help\n")


def parser():
    p = Parser(
        prog=PROG, formatter_class=argparse.RawDescriptionHelpFormatter,
        description="A Monte-Carlo dispersion study of pfam-sim's parafoil and payload: N "
                    "trajectories with dispersed wind, masses and geometry, from a release "
                    "altitude to the ground, integrated as one batch (RK4). Lengths in "
                    "metres, masses in kg; every draw is mean + sigma z, z normal.",
        epilog="Exit status: 0 success, 1 a value out of range or refused by the library "
               "(named), or an output error, 2 a usage error.")
    g = p.add_argument_group("study")
    g.add_argument("--n", type=int, default=1000, help="trajectories [1000]")
    g.add_argument("--seed", type=int, default=1, help="random seed, >= 0 [1]")
    g.add_argument("--duration", type=float, default=200.0,
                   help="longest flight, s; a trajectory ends earlier on the ground [200]")
    g.add_argument("--step", type=float, default=0.005, help="RK4 step, s [0.005]")
    g.add_argument("--altitude", type=float, default=500.0,
                   help="release altitude above the ground, m [500]")
    g.add_argument("--batch", type=int, default=2500,
                   help="trajectories per chunk (integrated together; a task with --dask) "
                        "[2500]")
    g.add_argument("--dask", nargs="?", const="", default=None, metavar="ADDRESS",
                   help="run the chunks on a Dask cluster: a LocalCluster (one process per "
                        "core) or the scheduler at ADDRESS, e.g. tcp://host:8786")
    g.add_argument("--workers", type=int, default=None,
                   help="processes of the LocalCluster [the cores]")
    g = p.add_argument_group("vehicle and scenario (pfam-sim's defaults)")
    g.add_argument("--payload-mass", type=float, default=8.0, help="mean [8]")
    g.add_argument("--payload-mass-sigma", type=float, default=0.5, help="[0.5]")
    g.add_argument("--canopy-mass", type=float, default=0.8, help="fabric, mean [0.8]")
    g.add_argument("--canopy-mass-sigma", type=float, default=0.05, help="[0.05]")
    g.add_argument("--span", type=float, default=3.0, help="b, tip caps included [3]")
    g.add_argument("--span-sigma", type=float, default=0.05, help="[0.05]")
    g.add_argument("--chord", type=float, default=1.0, help="c [1]")
    g.add_argument("--chord-sigma", type=float, default=0.02, help="[0.02]")
    g.add_argument("--thickness", type=float, default=0.15, help="t [0.15]")
    g.add_argument("--thickness-sigma", type=float, default=0.005, help="[0.005]")
    g.add_argument("--half-angle", type=float, default=0.611, help="Theta, rad [0.611]")
    g.add_argument("--half-angle-sigma", type=float, default=0.02, help="[0.02]")
    g.add_argument("--wind", type=_vec3, default=[0.0, 0.0, 0.0], metavar="N,E,D",
                   help="steady wind, earth axes, mean, m/s [0,0,0]")
    g.add_argument("--wind-sigma", type=_vec3, default=[1.0, 1.0, 0.2], metavar="N,E,D",
                   help="[1,1,0.2]")
    g.add_argument("--nominal", action="store_true",
                   help="every sigma 0: N copies of pfam-sim's Barrows run")
    g.add_argument("--density", type=float, default=1.225, help="air, kg/m^3 [1.225]")
    g.add_argument("--brake", type=float, default=0.5, help="asymmetric brake, -1..1 [0.5]")
    g.add_argument("--brake-time", type=float, default=15.0,
                   help="when the brake steps in, s [15]")
    g = p.add_argument_group("output")
    g.add_argument("--csv", default="monte-carlo.csv",
                   help="one row per trajectory [monte-carlo.csv]; '' skips it")
    g.add_argument("--svg", default="monte-carlo.svg",
                   help="the landing points [monte-carlo.svg]; '' skips it")
    g.add_argument("--png", default="", help="the landing points as PNG (needs matplotlib)")
    return p


def means_sigmas(o):
    mean = np.array(o.wind + [o.payload_mass, o.canopy_mass, o.span, o.chord, o.thickness,
                              o.half_angle])
    sigma = np.array(o.wind_sigma + [o.payload_mass_sigma, o.canopy_mass_sigma, o.span_sigma,
                                     o.chord_sigma, o.thickness_sigma, o.half_angle_sigma])
    if o.nominal:
        sigma[:] = 0.0
    return mean, sigma


def check(o):
    """Values the study cannot run with: StudyError naming the option."""
    def need(ok, text):
        if not ok:
            raise StudyError(text)
    need(1 <= o.n <= 10_000_000, f"--n must be in [1, 1e7], got {o.n}")
    need(o.seed >= 0, f"--seed must be >= 0, got {o.seed}")
    need(0.0 < o.duration <= 1e5, f"--duration must be in (0, 1e5], got {o.duration!r}")
    need(0.0 < o.step <= 0.1, f"--step must be in (0, 0.1], got {o.step!r}")
    need(o.duration / o.step <= 2e7, "--duration / --step must be at most 2e7")
    need(0.0 < o.altitude <= 1e5, f"--altitude must be in (0, 1e5], got {o.altitude!r}")
    need(o.batch >= 1, f"--batch must be >= 1, got {o.batch}")
    need(o.workers is None or o.workers >= 1, f"--workers must be >= 1, got {o.workers}")
    need(0.0 < o.density < math.inf, f"--density must be positive, got {o.density!r}")
    need(abs(o.brake) <= 1.0, f"--brake must be in [-1, 1], got {o.brake!r}")
    need(math.isfinite(o.brake_time), f"--brake-time must be finite, got {o.brake_time!r}")
    names = ["--wind (north)", "--wind (east)", "--wind (down)", "--payload-mass",
             "--canopy-mass", "--span", "--chord", "--thickness", "--half-angle"]
    mean, sigma = means_sigmas(o)
    for k, name in enumerate(names):
        need(math.isfinite(mean[k]), f"{name} must be finite, got {mean[k]!r}")
        sname = (name.replace(" (", "-sigma (") if name.startswith("--wind")
                 else name + "-sigma")
        need(0.0 <= sigma[k] < math.inf, f"{sname} must be >= 0 and finite, got {sigma[k]!r}")
    need(mean[3] > 0.0, f"--payload-mass must be positive, got {mean[3]!r}")
    need(mean[4] > 0.0, f"--canopy-mass must be positive, got {mean[4]!r}")
    if o.png:
        try:
            import matplotlib  # noqa: F401
        except ImportError:
            raise StudyError("--png needs matplotlib (Debian: apt-get install "
                             "python3-matplotlib); --svg needs nothing") from None


def main(argv=None):
    o = parser().parse_args(argv)  # exits 2 with one line on a wrong option
    try:
        return study(o)
    except StudyError as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        return 1


def study(o):
    check(o)
    check_targets([p for p in (o.csv, o.svg, o.png) if p])  # before the runs, not after
    mean, sigma = means_sigmas(o)
    ids = np.arange(o.n)
    inputs = draw(o.seed, ids, mean, sigma)
    parts = [(c, inputs[c]) for c in chunks(o.n, o.batch)]
    for c, inp in parts:  # every vehicle first: a refused draw is told before any run
        build(inp, c, o.density)
    sc = {"density": o.density, "step": o.step, "duration": o.duration,
          "altitude": o.altitude, "brake": o.brake, "brake_time": o.brake_time}
    t0 = time.perf_counter()
    last = [t0, 0]

    def progress(r):
        last[1] += 1
        now = time.perf_counter()
        if now - last[0] > 30.0:
            print(f"{PROG}: {last[1]} of {len(parts)} chunks, {now - t0:.0f} s", file=sys.stderr)
            last[0] = now
        return r

    workers = o.workers or os.cpu_count() or 1
    if o.dask is None:
        got, started = run_local(parts, sc, progress), None
        where = "one process"
    else:
        got, started = run_dask(o.dask, workers, parts, sc, progress)
        where = (f"Dask at {o.dask}" if o.dask
                 else f"Dask LocalCluster of {workers} process{'es' if workers != 1 else ''}")
    wall = time.perf_counter() - t0
    for r in got:
        if "error" in r:
            raise StudyError(r["error"])
    res = {k: np.concatenate([r[k] for r in got]) for k in OUTCOMES}
    st = landing_stats(res)
    steps = max(1, int(math.ceil(o.duration / o.step - 1e-9)))
    flown = float(np.sum(res["t_end_s"]))
    lines = [
        f"{PROG}: parafoil_am {pfam.version()}, {o.n} trajectories, seed {o.seed}, RK4 step "
        f"{o.step:g} s, at most {o.duration:g} s ({steps} steps), from {o.altitude:g} m",
        f"  brake {o.brake:g} at t = {o.brake_time:g} s; chunks of {o.batch} on {where}",
        f"  landed: {st['landed']} of {o.n}" + (
            f", after {np.min(res['t_end_s'][res['landed'] == 1]):.4g} to "
            f"{np.max(res['t_end_s'][res['landed'] == 1]):.4g} s" if st["landed"] else ""),
        f"  {'landing' if st['landed'] else 'final'} point (north, east): mean "
        f"({st['north']:.6g}, {st['east']:.6g}) m, sd ({st['sd_north']:.4g}, "
        f"{st['sd_east']:.4g}) m, CEP {st['cep']:.4g} m, farthest {st['max_miss']:.4g} m",
        f"  turn rate at the end: mean {np.mean(res['turn_rate_dps']):.4g} deg/s, sd "
        f"{np.std(res['turn_rate_dps']):.3g}",
        f"  wall time {wall:.3f} s: {flown / wall if wall > 0 else math.inf:.4g} simulated "
        f"seconds per second" + ("" if started is None else
                                 f" (of which {started:.3f} s starting or reaching the cluster)"),
    ]
    files = []
    if o.csv:
        text = csv_text(inputs, res)
        files.append((o.csv, lambda f: f.write(text)))
    title = (f"Landing points of {o.n} trajectories (seed {o.seed})" if st["landed"]
             else f"Points after {o.duration:g} s of {o.n} trajectories (seed {o.seed})",
             f"wind sd ({sigma[0]:g}, {sigma[1]:g}, {sigma[2]:g}) m/s about ({mean[0]:g}, "
             f"{mean[1]:g}, {mean[2]:g}); brake {o.brake:g} at {o.brake_time:g} s")
    if o.svg:
        svg = svg_text(res, st, title)
        files.append((o.svg, lambda f: f.write(svg)))
    if o.png:
        def png(path):
            png_write(path, res, st, title)
        png.takes_path = True
        files.append((o.png, png))
    write_files(files)
    if files:
        lines.append("  wrote " + " and ".join(p for p, _ in files))
    try:
        print("\n".join(lines))
        sys.stdout.flush()
    except OSError as e:
        raise StudyError(f"error writing standard output: {e.strerror or e}") from None
    return 0


if __name__ == "__main__":
    sys.exit(main())
