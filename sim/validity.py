"""Where the linear model stops being physics: the amplitude at which a tyre would pull.

The linear model (Eq. (1)) gives the rail-on-roller force ``F_i = k1 (u_i - x_i) + c1 (u_i' -
x_i')`` along ``+x`` (output ``F1..F4``).  The tyre of roller ``i`` is pressed on its rail by the
preload ``P0`` (Sec. 2.4, the contact force at the strain limit), so its compression force is

    N_i(t) = P0 + s_i F_i(t),      s_i = +1 (left rail, rollers 1, 2), -1 (right rail, 3, 4)

with the rail displacement ``u_i`` positive along ``+x`` on both rails (see
:mod:`derivation.contact_model`).  The linear model is linear in the amplitude ``H``: ``F_i = H
f_i(t)``, so the first amplitude at which some ``N_i`` reaches zero is exactly

    H_loss = P0 / max_{i, t} (-s_i f_i(t)).

The maximum is taken over the samples of a record at :data:`FS` (5 kHz: a peak of the 83 Hz
roller mode is then under-read by at most ``(pi 83 / 5000)^2 / 2 ~ 1.4e-3``; the largest unloading
of the stepped and pulsed rails comes at a rail jump, which lies on a sample).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from elevib.sim import _kernels
from elevib.sim import contact as ct
from elevib.sim.params import Parameters
from elevib.sim.run import Settings, response

#: Sampling rate of the records the maximum is taken over [Hz].
FS = 5_000.0
#: Amplitude of the unit run [m] (any value gives the same ratio: the model is linear).
H_UNIT = 1e-3
#: "from rest" and "steady" (the exact periodic steady state, no start-up transient).
STATES = {"rest": "rest", "steady": "periodic"}


def preload(p: Parameters) -> float:
    """``P0``: the contact force at the strain limit (Eqs. (12)-(14)) [N]."""
    from elevib.sim.hertz import roller_rail

    return float(ct.preload_at_strain(roller_rail(p), p.strain_limit))


@dataclass(frozen=True)
class ContactLoss:
    """The first loss of contact of the linear model.

    Attributes
    ----------
    amplitude : float
        ``H_loss`` [m] (``inf`` when no tyre is ever unloaded, e.g. symmetrical rails at rest).
    per_H : float
        Largest unloading per metre of ``H``, ``max(-s_i f_i)`` [N/m].
    roller : int
        Roller (1..4) unloaded first.
    time : float
        When [s].
    preload : float
        ``P0`` [N].
    """

    amplitude: float
    per_H: float
    roller: int
    time: float
    preload: float


def contact_loss(
    p: Parameters,
    excitation: str,
    distribution: str,
    state: str = "rest",
    settings: Settings | None = None,
) -> ContactLoss:
    """``H_loss`` of one case of the linear model (see the module docstring).

    Parameters
    ----------
    p : Parameters
    excitation, distribution : str
        As :func:`sim.run.response`.
    state : {"rest", "steady"}
        From rest (with the start-up transient) or in the periodic steady state.
    settings : Settings, optional
        Record length and the other settings; ``fs`` and ``initial_state`` are overridden.
    """
    if state not in STATES:
        raise ValueError(f"state = {state!r}: must be one of {', '.join(STATES)}")
    s = (settings or Settings()).replace(fs=FS, initial_state=STATES[state])
    r = response(
        p, excitation, distribution, H_UNIT, s, outputs=("F1", "F2", "F3", "F4"), final_state=False
    )
    signs = np.asarray(_kernels.CONTACT_SIGNS, dtype=float)[:, None]
    unload = -signs * r.y / H_UNIT  # N per metre of H
    k = int(np.argmax(unload))
    i, j = np.unravel_index(k, unload.shape)
    per_h = float(unload[i, j])
    p0 = preload(p)
    amp = p0 / per_h if per_h > 0 else float("inf")
    return ContactLoss(amp, per_h, int(i) + 1, float(r.t[j]), p0)
