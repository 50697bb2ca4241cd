"""Independent reference physics for the tests, written from the equations of motion
(docs/DESIGN.md, "The model"), not from the FMU: the quarter car's state matrix."""

import numpy as np


def quarter_car_matrix(p):
    """`A` of `x' = A x + B zg`, `x = [z2', z2, z1', z1]`, for the parameters `p` (m1, m2, kw,
    ks, c); `zg` enters the wheel's row with `kw / m1`."""
    m1, m2, kw, ks, c = (p[k] for k in ("m1", "m2", "kw", "ks", "c"))
    return np.array(
        [
            [-c / m2, -ks / m2, c / m2, ks / m2],
            [1, 0, 0, 0],
            [c / m1, ks / m1, -c / m1, -(ks + kw) / m1],
            [0, 0, 1, 0],
        ]
    )
