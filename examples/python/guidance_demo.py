"""guidance_demo: a heading controller steering a simulated parafoil.

A guidance-style loop of the kind prototyped before porting to C: the
vehicle of pfam-sim (the paper's arched canopy, Snowflake aerodynamic
coefficients applied at the canopy, a payload below the confluence point), its
dynamics from the parafoil_am package (accelerations(), the C library's
pfam_accelerations, with the Barrows apparent mass), and a
proportional-derivative heading controller on the asymmetric brake. Prints a summary, and saves a plot if matplotlib is importable.

Run, with the package installed as the README says (a venv v):
  v/bin/python examples/python/guidance_demo.py [target heading, deg]
Headings are compared modulo 360 degrees (270 is reached by turning left to
-90). Exit status: 0 success, 1 an error writing standard output, 2 a
heading that is not a number from -360 to 360.
"""

import math
import sys

import parafoil_am as pfam

RHO, G = 1.225, 9.80665
B, C, S = 3.0, 1.0, 3.0
K = dict(CL0=0.091, CLa=0.90, CD0=0.25, CDa2=0.12, CYb=-0.23, Clb=-0.036, Clp=-0.84,
         Clr=-0.082, Clda=-0.0035, Cm0=0.35, Cma=-0.72, Cmq=-1.49, Cnb=-0.0015, Cnp=-0.082,
         Cnr=-0.27, Cnda=0.0115)


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dcm(phi, th, psi):  # body to earth (NED), 3-2-1 Euler angles
    cf, sf, ct, st, cp, sp = (math.cos(phi), math.sin(phi), math.cos(th), math.sin(th),
                              math.cos(psi), math.sin(psi))
    return ((ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp),
            (ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp),
            (-st, sf * ct, cf * ct))


def main(target_deg=90.0):
    canopy = pfam.Canopy(B, C, 0.15, 2.5, 0.611)
    terms = pfam.arched_terms(canopy)
    m_can, m_pay = 0.8 + 0.44, 8.0  # canopy solid + enclosed air, payload
    z_can, z_pay = -terms.a_pc, 0.25
    z_cg = (m_can * z_can + m_pay * z_pay) / (m_can + m_pay)
    J = [[m_can * (z_can - z_cg) ** 2 + m_pay * (z_pay - z_cg) ** 2 + 1.2, 0, 0],
         [0, m_can * (z_can - z_cg) ** 2 + m_pay * (z_pay - z_cg) ** 2 + 0.2, 0],
         [0, 0, 1.1]]
    A_real = pfam.rigid_matrix(m_can + m_pay, (0, 0, 0), J)
    A_app = pfam.matrix(terms, RHO, (0.0, 0.0, z_cg))  # about the centre of mass
    r_aero = (0.0, 0.0, z_can - z_cg)
    m_solid = 0.8 + m_pay
    r_solid = (0.0, 0.0, (0.8 * z_can + m_pay * z_pay) / m_solid - z_cg)

    v, w = [9.0 * math.cos(0.45), 0.0, 9.0 * math.sin(0.45)], [0.0, 0.0, 0.0]
    phi = th = psi = 0.0
    target = math.radians(target_deg)
    dt, t, log = 0.01, 0.0, []
    for _ in range(6000):  # 60 s
        err = math.atan2(math.sin(target - psi), math.cos(target - psi))
        psi_dot = (w[1] * math.sin(phi) + w[2] * math.cos(phi)) / math.cos(th)
        da = max(-1.0, min(1.0, 1.5 * err - 1.0 * psi_dot))  # the controller
        # aerodynamics at the canopy, gravity on the solid mass
        va = [a + b for a, b in zip(v, cross(w, r_aero))]
        V = math.sqrt(sum(x * x for x in va))
        al, be = math.atan2(va[2], va[0]), math.asin(va[1] / V)
        q = 0.5 * RHO * V * V
        CL, CD = K["CL0"] + K["CLa"] * al, K["CD0"] + K["CDa2"] * al * al
        f = [-q * S * CD * x / V for x in va]
        f[0] += q * S * CL * math.sin(al)
        f[2] -= q * S * CL * math.cos(al)
        f[1] += q * S * K["CYb"] * be
        ph, qh, rh = w[0] * B / (2 * V), w[1] * C / (2 * V), w[2] * B / (2 * V)
        g = [q * S * B * (K["Clb"] * be + K["Clp"] * ph + K["Clr"] * rh + K["Clda"] * da),
             q * S * C * (K["Cm0"] + K["Cma"] * al + K["Cmq"] * qh),
             q * S * B * (K["Cnb"] * be + K["Cnp"] * ph + K["Cnr"] * rh + K["Cnda"] * da)]
        g = [a + b for a, b in zip(g, cross(r_aero, f))]
        R = dcm(phi, th, psi)
        fg = [m_solid * G * R[2][i] for i in range(3)]
        f = [a + b for a, b in zip(f, fg)]
        g = [a + b for a, b in zip(g, cross(r_solid, fg))]
        dv, dw = pfam.accelerations(A_real, A_app, v, w, (0, 0, 0), f, g, omit_munk=True)
        # Euler-angle kinematics, explicit Euler step (a prototype, not a reference)
        phi += dt * (w[0] + (w[1] * math.sin(phi) + w[2] * math.cos(phi)) * math.tan(th))
        th += dt * (w[1] * math.cos(phi) - w[2] * math.sin(phi))
        psi += dt * psi_dot
        v = [a + dt * b for a, b in zip(v, dv)]
        w = [a + dt * b for a, b in zip(w, dw)]
        t += dt
        log.append((t, math.degrees(psi), math.degrees(phi), da))

    final = log[-1]
    # the heading as the angle nearest the target: psi turns the short way
    # round (a target of 270 is flown as -90), so compare modulo 360
    near = [target_deg + math.remainder(s[1] - target_deg, 360.0) for s in log]
    settle = next((s[0] for s, h in zip(log, near) if abs(h - target_deg) < 5.0), None)
    reached = (f"reached within 5 deg at t = {settle:.1f} s" if settle is not None
               else f"not within 5 deg by t = {final[0]:.0f} s")
    print(f"parafoil_am {pfam.version()} ({pfam.__file__})")
    print(f"target heading {target_deg:g} deg: {reached}; "
          f"at t = {final[0]:.0f} s heading {near[-1] + 0.0:.1f} deg, "
          f"bank {final[2] + 0.0:.1f} deg, brake {final[3] + 0.0:+.2f}")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("(matplotlib not importable: no plot)")
        return log
    ts = [s[0] for s in log]
    fig, ax = plt.subplots(2, 1, sharex=True, figsize=(7, 5))
    ax[0].plot(ts, [s[1] for s in log], label="heading")
    ax[0].axhline(target_deg, ls="--", c="gray", label="target")
    ax[0].set_ylabel("deg")
    ax[0].legend()
    ax[1].plot(ts, [s[3] for s in log])
    ax[1].set_ylabel("asymmetric brake")
    ax[1].set_xlabel("time [s]")
    fig.savefig("guidance_demo.png", dpi=100)
    print("saved guidance_demo.png")
    return log


def run(argv):
    """The command line: one optional heading in degrees; the exit status."""
    if len(argv) > 1:
        print(f"guidance_demo: one target heading, got {len(argv)} arguments", file=sys.stderr)
        return 2
    try:
        heading = float(argv[0]) if argv else 90.0
    except ValueError:
        heading = math.nan
    if not abs(heading) <= 360.0:  # NaN too
        print(f"guidance_demo: the target heading wants degrees from -360 to 360, got "
              f"'{argv[0]}'", file=sys.stderr)
        return 2
    try:
        main(heading)
        sys.stdout.flush()
    except OSError as e:  # a summary that did not reach standard output
        print(f"guidance_demo: error writing standard output: {e.strerror or e}",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(run(sys.argv[1:]))
