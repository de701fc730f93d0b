"""The AFTC-ISM paper's controllers as co-simulation step functions.

=================  ==========================================  =====================
name               law                                         class
=================  ==========================================  =====================
``aftc_ism``       AFTC-ISM, (16)-(29) with (45)-(47)          :class:`AftcIsm`
``rftc_ism``       RFTC-ISM, (16)-(30), known k0, k1           :class:`RftcIsm`
``anftsmc``        ANFTSMC, (63)-(65)                          :class:`Anftsmc`
``fibc``           FIBC, (59)-(62)                             :class:`Fibc`
``pd``             computed-torque PD on the nominal model     :class:`ComputedTorquePd`
=================  ==========================================  =====================

All take the measured q, dq and the reference qRef, dqRef, ddqRef, and output tau, e = q - qRef,
de = dq - dqRef and their internal signals. Parameters default to the paper's Table 1.
"""

from .aftc_ism import AftcIsm
from .anftsmc import Anftsmc
from .common import ControllerError
from .fibc import Fibc
from .pd import ComputedTorquePd
from .rftc_ism import RftcIsm

CONTROLLERS = {
    "aftc_ism": AftcIsm,
    "rftc_ism": RftcIsm,
    "anftsmc": Anftsmc,
    "fibc": Fibc,
    "pd": ComputedTorquePd,
}
"""Controller classes by short name."""

__all__ = ["AftcIsm", "RftcIsm", "Anftsmc", "Fibc", "ComputedTorquePd", "ControllerError", "CONTROLLERS"]
