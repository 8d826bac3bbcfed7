"""Independent solves the tests compare the package against (not part of symmoor).

:func:`fsolve_mean_offset`: the a-priori mean position of the dual model by scipy ``fsolve``
on closed-form loads. It shares with :func:`symmoor.model.mean_equilibrium` (the spar graph's
own equilibrium) only the line tables: the loads are :meth:`symmoor.hull.HullModel.mean_load`
(mean wind ``1/2 rho_a C_s A U^2``, steady current drag ``1/2 rho C_d D u_c^2`` summed over the
strips, the mean drift), the hydrostatics the linear stiffness ``K_hs``, and the mooring the
numpy-evaluated :func:`symmoor.mooring.restoring_function` of the static tables.
"""

import numpy as np
from scipy.optimize import fsolve

from symmoor.kinematics import DOFS
from symmoor.mooring import restoring_function


def fsolve_mean_offset(parts, hull) -> np.ndarray:
    """Static equilibrium pose (6) under ``hull.mean_load()`` with static line stiffness."""
    load = hull.mean_load().total
    K_hs = hull.hydrostatic_stiffness()
    free = [DOFS.index(d) for d in hull.dofs]
    moor = restoring_function(parts.tables, "static")
    f0 = np.asarray(moor(np.zeros(6))[0]).ravel()      # zero offset is in vertical balance

    def residual(qf):
        q = np.zeros(6)
        q[free] = qf
        return (np.asarray(moor(q)[0]).ravel() - f0 + load - K_hs @ q)[free] / 1e6

    qf, _info, ok, msg = fsolve(residual, np.zeros(len(free)), full_output=True, xtol=1e-12)
    assert ok == 1, msg
    q = np.zeros(6)
    q[free] = qf
    return q


def static_tensions(parts, q) -> list[float]:
    """Every line's static-table tension [N] at the pose ``q``."""
    return [float(t.tension(*parts.case.mooring.span(t.spec, q))) for t in parts.tables]
