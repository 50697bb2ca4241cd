"""Independent reference physics for the tests, written from the equations of motion
(docs/DESIGN.md, "The model") and the standards, not from the FMU: the quarter car's state
matrix, ISO 2631-1's Wk weighting, and the exact step of a linear system under inputs that are
polynomials over the step."""

import numpy as np
from scipy.linalg import expm

# The paper's linear corner in the FMU's terms: the linear tire and no stops (the model the
# closed-form references here are of).
LINEAR_CORNER = {"tire.contact": 2, "bumpStop.stiffness": 0.0, "reboundStop.stiffness": 0.0}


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


def exact_step(A, x, h, couplings):
    """x after h, with x' = A x + sum of b q(t) over the couplings (q, b): each input
    q(t) = q0 + q1 t + q2 t^2 / 2 over the step, by one matrix exponential of the system
    augmented with the inputs' Taylor chains."""
    n = len(x)
    size = n + 3 * len(couplings)
    M = np.zeros((size, size))
    M[:n, :n] = A
    y = np.zeros(size)
    y[:n] = x
    for k, (chain, b) in enumerate(couplings):
        first = n + 3 * k
        M[first, first + 1] = 1.0
        M[first + 1, first + 2] = 1.0
        y[first : first + 3] = chain
        M[:n, first] += b
    return (expm(M * h) @ y)[:n]


def wk_sections():
    """The four second-order sections of Wk (ISO 2631-1, Table A.2) as (numerator,
    denominator) polynomials: high-pass, low-pass, acceleration-velocity transition, upward
    step."""
    w = lambda f: 2 * np.pi * f  # noqa: E731
    w1, w2, w3, w4, w5, w6 = w(0.4), w(100), w(12.5), w(12.5), w(2.37), w(3.35)
    q1 = q2 = 1 / np.sqrt(2)
    q4, q5, q6 = 0.63, 0.91, 0.91
    sections = [
        ([1, 0, 0], [1, w1 / q1, w1**2]),
        ([w2**2], [1, w2 / q2, w2**2]),
        ([1 / w3, 1], [1 / w4**2, 1 / (q4 * w4), 1]),
        ([(2.37 / 3.35) ** 2 / w5**2, (2.37 / 3.35) ** 2 / (q5 * w5), (2.37 / 3.35) ** 2], [1 / w6**2, 1 / (q6 * w6), 1]),
    ]
    return sections


def wk_transfer_function():
    """Wk of ISO 2631-1 as one scipy transfer function, from the standard's formulas."""
    num, den = np.array([1.0]), np.array([1.0])
    for n, d in wk_sections():
        num, den = np.polymul(num, n), np.polymul(den, d)
    return num, den


def wk_state_space():
    """A well-scaled realization of Wk for exact stepping: the standard's four second-order
    sections (`wk_sections`), each by scipy's tf2ss, in cascade, then balanced."""
    import scipy.linalg
    import scipy.signal

    A = np.zeros((0, 0))
    B = np.zeros((0, 1))
    C = np.zeros((1, 0))
    D = np.array([[1.0]])
    for num, den in wk_sections():
        a2, b2, c2, d2 = scipy.signal.tf2ss(num, den)
        n = A.shape[0]
        A_next = np.zeros((n + 2, n + 2))
        A_next[:n, :n] = A
        A_next[n:, :n] = b2 @ C
        A_next[n:, n:] = a2
        B = np.vstack([B, b2 @ D])
        C = np.hstack([d2 @ C, c2])
        D = d2 @ D
        A = A_next
    _, (scale, _) = scipy.linalg.matrix_balance(A, separate=True, permute=False)
    return A * scale[None, :] / scale[:, None], B / scale[:, None], C * scale[None, :], D


def right_sided_derivatives(ahead, y0, h):
    """The first and second time derivatives at 0 of a signal with `y0` now and `ahead(t)`
    later, by one-sided finite differences over `h` and `2 h` (second order in `h` for the
    first, first order for the second)."""
    y1, y2 = ahead(h), ahead(2 * h)
    return (-3 * y0 + 4 * y1 - y2) / (2 * h), (y0 - 2 * y1 + y2) / h**2
