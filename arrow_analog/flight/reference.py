"""The Arrow's equations of motion in engineering units, the cards read as the machine reads them.

This is the yardstick the patch is checked against: sheet 1's equations,
written directly in feet, seconds and degrees, integrated with scipy's
``solve_ivp`` at tight tolerance.  Every aerodynamic function is taken from
the function cards exactly as a card delivers it: piecewise linear between
its taps, clamped at the ends, the damping cards giving M × derivative as
tabulated (so the reference and the machine share the cards' approximation,
not only their data).

State (:data:`STATE`): ``V`` (ft/s), ``alpha``, ``beta`` (deg), ``p``, ``q``,
``r`` (deg/s), ``phi``, ``theta``, ``psi`` (deg), ``h`` (ft); the longitudinal
equations (sheets 3.1, 3.2, 3.4, 3.7, 3.8) and the lateral ones (sheets 3.3,
3.5, 3.6, 3.18).  Controls (:class:`Controls`): elevator ``de``, aileron
``da``, rudder ``dr`` (deg, positive trailing edge down) and power lever
``pla`` (0..1 a fraction of military thrust, 1..2 military to full
afterburner).

Equations (sheet 1, repaired; each repair named):

* ``V' = V α (α' - q)/57.3² - g sin θ + (T cos i + F_x)/m`` — the OCR's
  "g θ/57.3" is read as g sin θ (the component of weight along the flight
  path); i, the thrust inclination, is not given and is taken as 0.
* ``α' = q - p β/57.3 + (57.3/V) (g cos θ cos φ - V' α/57.3 + F_z/m)`` — the
  OCR's "α̈" is α'.  V' and α' depend on each other; both are solved together.
* ``β' = α p/57.3 - r + (57.3/V) (g cos θ sin φ - V' β/57.3 + Y/m)``.
* ``q' = 57.3 ΣM / I_y + ((I_z - I_x) r p - I_xz p²)/(57.3 I_y)`` (the
  thrust-offset term 57.3 e T / I_y: e not given, 0).
* ``p' = (I_xz/I_x)(r' + p q/57.3) + 57.3 ΣL/I_x`` and
  ``r' = (I_xz/I_z) p' + ((I_x - I_y)/I_z) p q/57.3 + 57.3 ΣN/I_z`` (ΣL, ΣN the
  rolling and yawing moments): each holds the other; both are solved together.
* Euler angles (sheet 3.18): ``φ' = p + (q sin φ + r cos φ) tan θ``,
  ``θ' = q cos φ - r sin φ``, ``ψ' = (q sin φ + r cos φ)/cos θ``;
  altitude (sheet 3.7): ``h' = V (sin θ - (α/57.3) cos θ cos φ - (β/57.3) cos θ sin φ)``.
* Lift and drag resolve into body axes with small α, as the 57.3 factors of
  the report do: ``F_z = -L - D α/57.3``, ``F_x = L α/57.3 - D``.

Coefficients (sheet 1 and the card table; card numbers in brackets):

* ``CL = CLαE (α - α0E)/57.3 + CLδeE δe/57.3`` with
  ``CLαE = [2] - [3]·g1[66]``, ``α0E = [58] - [59]·g2[92]``,
  ``CLδeE = [4] - [5]·g3[67]``;
* ``CD = [6] + [7] CL² + 2 [8] CL + [9] CL δe + [10] δe²``
  (C(CL+E)² = C CL² + 2 CE CL + CE², card 6 being CD0 + CE²);
* ``CM = [13] - [14]·g9[68] - [15]·CLα + ([16] - [17]·g10[69]) δe/57.3 + [60] δe²``
  where ``CLα = CLαE (α - α0E)/57.3`` is the α part of the lift (card 15's
  input "40 CL(α)") and card 15 is (a.c. - c.g.)/c̄, so its moment is nose-down;
* pitch damping, as the cards deliver it (M × derivative, excited by aρ/a0ρ0):
  ``q'_damp = 1.907 (aρ/a0ρ0) ([18] q + [19] α')`` deg/s²;
* static moment and forces on ``Q = ½ γ P0 (P/P0)[93] M²`` with
  ``M = V (1/a)[84]``;
* thrust, per engine, ``[76] + [77] M + [78] M²`` (military) and
  ``[79] + [80] M + [81] M² + [82] M³`` (afterburner), two engines;
* the lateral coefficients CY, Cn, Cl from cards 20-46, 63 and 70-75 in sheet
  1's forms (:meth:`Reference.lateral`), with roll and yaw damping as the cards
  deliver them: ``27.04 (aρ/a0ρ0) ([45] - [46]·g26[75]) p`` and
  ``4.485 (aρ/a0ρ0) ([36] r + [37] p)``.
"""
from __future__ import annotations

import bisect
import math
from dataclasses import dataclass

import numpy as np

from ..cards import load_cards
from . import aircraft as ac

#: the state, in the order of :meth:`Reference.derivatives` (the quantities of the patch's integrators)
STATE = ("V", "alpha", "beta", "p", "q", "r", "phi", "theta", "psi", "h")
#: the pilot's controls, fields of :class:`Controls` (the quantities of the patch's control inputs)
CONTROLS = ("de", "da", "dr", "pla")
LONGITUDINAL = ("V", "alpha", "q", "theta", "h")
LATERAL = ("beta", "p", "r", "phi", "psi")
# the sheets' constants as printed (the machine's pot settings), not recomputed
K_PITCH_DAMP = ac.PRINTED_NOTES["S c^2 a0 rho0 / 4 Iy"]    # 1.907
K_PITCH = ac.PRINTED_NOTES["S P0 gamma c / 2 Iy"]          # 140.78
K_YAW_DAMP = ac.PRINTED_NOTES["S b^2 a0 rho0 / 4 Iz"]      # 4.485
K_YAW = ac.PRINTED_NOTES["S P0 gamma b / 2 Iz"]            # 200.25
K_ROLL_DAMP = ac.S * ac.B**2 * ac.A0 * ac.RHO0 / (4 * ac.IX)   # 27.04 (no sheet note: computed)
K_ROLL = ac.S * ac.P0 * ac.GAMMA * ac.B / (2 * ac.IX)           # 1206.3 (no sheet note: computed)


@dataclass(frozen=True)
class Controls:
    """Elevator, aileron, rudder (deg) and power lever (0..1 military fraction, 1..2 into afterburner)."""

    de: float = 0.0
    pla: float = 1.0
    thrust: float | None = None     # lb: when given, the thrust itself (trim solves for it)
    da: float = 0.0
    dr: float = 0.0


class Reference:
    """The equations of motion, all ten states, in engineering units, on a card set."""

    def __init__(self, cards=None):
        if cards is None:
            cards = load_cards("cg29")
        self.cards = cards
        self._tab = {}
        for n, c in cards.items():
            if not c.blank:
                # what the card delivers, per unit of its scale: M x value on the damping cards
                self._tab[n] = (np.asarray(c.taps, float).tolist(),
                                (np.asarray(c.fractions, float) / c.scale).tolist())

    def f(self, n: int, x: float) -> float:
        """Card n's function at x (Mach or feet), piecewise linear and clamped, as on the machine.

        The arithmetic is ``np.interp``'s, step for step (so the result is the
        same to the bit), written for one point in plain Python: the equations
        read some seventy cards per evaluation, and numpy's call costs more than
        the interpolation.
        """
        taps, vals = self._tab[n]
        x = float(x)
        if x != x:
            return x
        if x < taps[0]:
            return vals[0]
        if x >= taps[-1]:
            return vals[-1]
        j = bisect.bisect_right(taps, x) - 1
        if taps[j] == x:
            return vals[j]
        return (vals[j + 1] - vals[j]) / (taps[j + 1] - taps[j]) * (x - taps[j]) + vals[j]

    # ------------------------------------------------------------------ pieces
    def atmosphere(self, h):
        """(1/a s/ft, P/P0, aρ/a0ρ0) from cards 84, 93, 86."""
        return self.f(84, h), self.f(93, h), self.f(86, h)

    def lift(self, M, h, alpha, de):
        """(CL, CL from α alone, CLαE per rad, α0E deg)."""
        cla = self.f(2, M) - self.f(3, M) * self.f(66, h)
        a0 = self.f(58, M) - self.f(59, M) * self.f(92, h)
        cld = self.f(4, M) - self.f(5, M) * self.f(67, h)
        cl_alpha = cla * (alpha - a0) / ac.DEG
        return cl_alpha + cld * de / ac.DEG, cl_alpha, cla, a0

    def drag(self, M, CL, de):
        return (self.f(6, M) + self.f(7, M) * CL * CL + 2.0 * self.f(8, M) * CL
                + self.f(9, M) * CL * de + self.f(10, M) * de * de)

    def moment(self, M, h, cl_alpha, de):
        """The static pitching-moment coefficient (damping apart)."""
        cm0 = self.f(13, M) - self.f(14, M) * self.f(68, h)
        cmd = self.f(16, M) - self.f(17, M) * self.f(69, h)
        return cm0 - self.f(15, M) * cl_alpha + cmd * de / ac.DEG + self.f(60, M) * de * de

    def thrust(self, M, h, pla):
        """Total thrust, lb, of both engines at power lever ``pla``."""
        mil = self.f(76, h) + self.f(77, h) * M + self.f(78, h) * M * M
        ab = self.f(79, h) + self.f(80, h) * M + self.f(81, h) * M * M + self.f(82, h) * M ** 3
        per_engine = pla * mil if pla <= 1.0 else mil + (pla - 1.0) * (ab - mil)
        return ac.ENGINES * per_engine

    def thrust_limits(self, M, h):
        """(military, full afterburner) thrust, lb."""
        return self.thrust(M, h, 1.0), self.thrust(M, h, 2.0)

    # ------------------------------------------------------------------ equations
    def lateral(self, M, h, alpha, beta, u: Controls):
        """(CY, Cn, Cl, elastic tail load per unit q S) from cards 20-46, 63, 70-75, sheet 1's forms.

        Per radian of β, δr, δa; α in degrees.  The fin's elastic loss
        (f20 + f21 α) g20 takes side force off, and its load times the arm of
        card 44 takes yawing moment off; its rolling moment (the arm Z of sheet 1)
        has no value in the report and is left out.
        """
        a = alpha / ac.DEG
        g20 = self.f(71, h)
        elastic = (self.f(23, M) + self.f(24, M) * a) * g20
        cy_b = self.f(20, M) + self.f(63, M) * alpha - elastic
        cy_dr = self.f(25, M) - self.f(26, M) * self.f(70, h)
        cn_b = self.f(27, M) + self.f(28, M) * a
        cn_dr = (self.f(29, M) + self.f(30, M) * a) * (1.0 - self.f(31, M) * self.f(72, h))
        cn_da = (self.f(32, M) + self.f(34, M) * a) * (1.0 - self.f(35, M) * self.f(73, h))
        cl_b = self.f(39, M) + self.f(40, M) * a
        cl_dr = self.f(41, M) - self.f(42, M) * self.f(74, h)
        cl_da = self.f(43, M) * (1.0 - self.f(35, M) * self.f(73, h))
        b, dr, da = beta / ac.DEG, u.dr / ac.DEG, u.da / ac.DEG
        CY = cy_b * b + cy_dr * dr
        Cn = cn_b * b + cn_dr * dr + cn_da * da
        Cl = cl_b * b + cl_dr * dr + cl_da * da
        return CY, Cn, Cl, elastic * b

    def _terms(self, x, u: Controls) -> dict:
        """The equations at state x: the ten rates and the terms they are made of.

        The one computation behind both :meth:`derivatives` (which takes the
        rates) and :meth:`signals` (which names every term as a net's
        quantity), so that what the solver integrates and what the static
        check reads cannot drift apart.
        """
        V, alpha, beta, p, q, r, phi, theta, psi, h = x
        inv_a, p_ratio, arho = self.atmosphere(h)
        M = V * inv_a
        mpp = M * M * p_ratio
        Qs = 0.5 * ac.GAMMA * ac.P0 * mpp * ac.S
        CL, cl_alpha, cla, a0 = self.lift(M, h, alpha, u.de)
        CD = self.drag(M, CL, u.de)
        CY, Cn, Cl, etl = self.lateral(M, h, alpha, beta, u)
        L, D, Y = Qs * CL, Qs * CD, Qs * CY
        T = self.thrust(M, h, u.pla) if u.thrust is None else u.thrust
        fz = -L - D * alpha / ac.DEG
        fx = L * alpha / ac.DEG - D
        th, ph = math.radians(theta), math.radians(phi)
        sth, cth, sph, cph = math.sin(th), math.cos(th), math.sin(ph), math.cos(ph)
        # V' and alpha' together (sheet 1: each holds the other)
        A = V * alpha / ac.DEG**2
        Bv = -ac.G * sth + (T + fx) / ac.MASS - A * q
        C = q - p * beta / ac.DEG + ac.DEG / V * (ac.G * cth * cph + fz / ac.MASS)
        Vdot = (A * C + Bv) / (1.0 + A * alpha / V)
        adot = C - alpha / V * Vdot
        By = ac.G * cth * sph - Vdot * beta / ac.DEG + Y / ac.MASS
        bdot = alpha * p / ac.DEG - r + ac.DEG / V * By
        # moments
        cm = self.moment(M, h, cl_alpha, u.de)
        qdot = (ac.DEG * K_PITCH * mpp * cm
                + K_PITCH_DAMP * arho * (self.f(18, M) * q + self.f(19, M) * adot)
                + ((ac.IZ - ac.IX) * r * p - ac.IXZ * p * p) / (ac.IY * ac.DEG))
        g26 = self.f(75, h)
        pd_aero = (ac.DEG * K_ROLL * mpp * Cl
                   + K_ROLL_DAMP * arho * (self.f(45, M) - self.f(46, M) * g26) * p)
        rd_aero = (ac.DEG * K_YAW * mpp * Cn
                   + K_YAW_DAMP * arho * (self.f(36, M) * r + self.f(37, M) * p)
                   + ac.DEG * Qs * etl * self.f(44, M) / ac.IZ)   # the fin's elastic load on card 44's arm (ft)
        k1, k2, k3 = ac.IXZ / ac.IX, ac.IXZ / ac.IZ, (ac.IX - ac.IY) / ac.IZ
        Ap = k1 * p * q / ac.DEG + pd_aero
        Br = k3 * p * q / ac.DEG + rd_aero
        pdot = (Ap + k1 * Br) / (1.0 - k1 * k2)
        rdot = (Br + k2 * Ap) / (1.0 - k1 * k2)
        # Euler angles (sheet 3.18) and altitude (sheet 3.7)
        qr = q * sph + r * cph
        phidot = p + qr * sth / cth
        thetadot = q * cph - r * sph
        psidot = qr / cth
        hdot = V * (sth - alpha / ac.DEG * cth * cph - beta / ac.DEG * cth * sph)
        return dict(V=V, alpha=alpha, beta=beta, p=p, q=q, r=r, phi=phi, theta=theta, psi=psi, h=h,
                    inv_a=inv_a, p_ratio=p_ratio, arho=arho, M=M, mpp=mpp, Qs=Qs,
                    CL=CL, cl_alpha=cl_alpha, cla=cla, a0=a0, CD=CD, CY=CY, Cn=Cn, Cl=Cl, etl=etl,
                    L=L, D=D, Y=Y, T=T, fz=fz, fx=fx, sth=sth, cth=cth, sph=sph, cph=cph, By=By, cm=cm,
                    Vdot=Vdot, adot=adot, bdot=bdot, pdot=pdot, qdot=qdot, rdot=rdot,
                    phidot=phidot, thetadot=thetadot, psidot=psidot, hdot=hdot)

    def signals(self, x, u: Controls) -> dict:
        """Every quantity of the equations at state x, by name: what each net of the patch should carry.

        The patch's nets name these quantities (``quantity: CL``), so that the
        static check can read each amplifier against them.
        """
        t = self._terms(x, u)
        V, alpha, beta, p, q, h = t["V"], t["alpha"], t["beta"], t["p"], t["q"], t["h"]
        M, mpp, Qs, CL, CD, cm, Y = t["M"], t["mpp"], t["Qs"], t["CL"], t["CD"], t["cm"], t["Y"]
        a0, fz, fx, Vdot, adot, By = t["a0"], t["fz"], t["fx"], t["Vdot"], t["adot"], t["By"]
        sth, cth, sph, cph = t["sth"], t["cth"], t["sph"], t["cph"]
        return {
            "V": V, "alpha": alpha, "beta": beta, "p": p, "q": q, "r": t["r"], "phi": t["phi"],
            "theta": t["theta"], "psi": t["psi"], "h": h, "de": u.de, "da": u.da, "dr": u.dr, "pla": u.pla,
            "M": M, "M^2": M * M, "M^3": M ** 3, "P/P0": t["p_ratio"], "M^2 P/P0": mpp,
            "a rho/a0 rho0": t["arho"], "1/a": t["inv_a"], "alpha0E": a0, "alpha - alpha0E": alpha - a0,
            "CLalphaE": t["cla"], "CL": CL, "CL(alpha)": t["cl_alpha"], "CL^2": CL * CL, "CL de": CL * u.de,
            "de^2": u.de ** 2, "CD": CD, "CM": cm, "CY": t["CY"], "Cn": t["Cn"], "Cl": t["Cl"], "T": t["T"],
            "L": t["L"], "D": t["D"], "Y": Y, "Fx/m": fx / ac.MASS, "Fz/m": fz / ac.MASS, "Y/m": Y / ac.MASS,
            "Vdot": Vdot, "alphadot": adot, "alphadot - q": adot - q,
            "57.3 Bz/V": ac.DEG / V * (ac.G * cth * cph - Vdot * alpha / ac.DEG + fz / ac.MASS),
            "57.3 By/V": ac.DEG / V * By, "p beta": p * beta, "alpha p": alpha * p, "qdot": t["qdot"],
            "betadot": t["bdot"], "pdot": t["pdot"], "rdot": t["rdot"], "phidot": t["phidot"],
            "thetadot": t["thetadot"], "psidot": t["psidot"], "hdot": t["hdot"], "By": By,
            "sin theta": sth, "cos theta": cth, "sin phi": sph, "cos phi": cph,
            "cos theta cos phi": cth * cph, "cos theta sin phi": cth * sph,
            "nz": -fz / (ac.MASS * ac.G), "ny": Y / (ac.MASS * ac.G),
            "M^2 P/P0 CL": mpp * CL, "M^2 P/P0 CD": mpp * CD, "M^2 P/P0 CM": mpp * cm,
            "Bz": ac.G * cth * cph - Vdot * alpha / ac.DEG + fz / ac.MASS,
            "V alpha": V * alpha, "V alpha (alphadot - q)": V * alpha * (adot - q),
            "g1": self.f(66, h), "g2": self.f(92, h), "g3": self.f(67, h), "g9": self.f(68, h),
            "g10": self.f(69, h), "q_dyn": Qs / ac.S, "elastic tail load": Qs * t["etl"],
        }

    def derivatives(self, x, u: Controls) -> np.ndarray:
        """d/dt of the state (V, α, β, p, q, r, φ, θ, ψ, h) at x under controls u."""
        t = self._terms(x, u)
        return np.array([t["Vdot"], t["adot"], t["bdot"], t["pdot"], t["qdot"], t["rdot"],
                         t["phidot"], t["thetadot"], t["psidot"], t["hdot"]])

    def outputs(self, x, u: Controls) -> dict:
        """Derived quantities: Mach, CL, CD, CM, thrust, normal load factor."""
        s = self.signals(x, u)
        return {k: s[k] for k in ("M", "CL", "CD", "CM", "T", "nz", "q_dyn")}

    def simulate(self, x0, t_end, controls, t_eval=None, rtol=1e-10, atol=1e-9):
        """Integrate from x0 for t_end seconds; ``controls(t) -> Controls`` (or a Controls).

        Returns (t, X) with X of shape (len(t), 10), its columns in
        :data:`STATE` order.  solve_ivp's DOP853 at tight tolerance.  Controls
        that vary in time limit the step to 5 ms, because the solver cannot see
        a step in a control that falls inside one of its steps.  Constant
        controls need no limit: the cards' kinks lie in the state, where every
        stage of a step samples them and the error control shrinks the step
        across them (30 s across the M 0.9 and 30,000 ft taps agree with a
        5 ms limit to 1e-8 of each state's range).
        """
        from scipy.integrate import solve_ivp
        if callable(controls):
            rates, max_step = (lambda t, x: self.derivatives(x, controls(t))), 5e-3
        else:
            rates, max_step = (lambda t, x: self.derivatives(x, controls)), np.inf
        sol = solve_ivp(rates, (0.0, t_end), np.asarray(x0, float),
                        method="DOP853", rtol=rtol, atol=atol, t_eval=t_eval, max_step=max_step)
        if not sol.success:
            raise RuntimeError(f"reference integration failed: {sol.message}")
        return sol.t, sol.y.T
