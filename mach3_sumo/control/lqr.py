"""LLL: a time-varying LQR tracker of the planned trajectory (paper §3.3), batched over AVs.

The paper weights the 9-vector s = (x, y, theta, x', y', theta', x'', y'', theta'') with
Q = diag(5 I2, 7 I7) and the inputs with R = 0.01 I2. Our vehicle model (the kinematic bicycle of
`vehicle.py`) has the smaller state z = (x, y, theta, v) of the rear axle and inputs u = (delta, a), so the
tracker is an output-tracking LQR: the 9 outputs are

    y = g(z, u) = (x, y, theta, v cos theta, v sin theta, omega,
                   a cos theta - v omega sin theta, a sin theta + v omega cos theta, a tan(delta) / L),
    omega = v tan(delta) / L,

and over the horizon N = N^P = 4 steps it minimises

    J = sum_{n=0}^{N-1} [ (y_n - y*_n)' Q (y_n - y*_n) + (u_n - u*_n)' R (u_n - u*_n) ] + (y_N - y*_N)' Q (y_N - y*_N)

subject to z_{n+1} = f(z_n, u_n), with y*_n the planned trajectory's outputs and u*_n = (atan(L kappa*_n),
a*_n) its nominal inputs (the paper linearises about a* = 0; penalising the deviation from the nominal
input instead keeps R from pulling the car out of curves). Terminal outputs use u*_N.

f and g are linearised along the current guess (A = df/dz, B = df/du, C = dg/dz, D = dg/du, analytic),
the Riccati difference equations with the cross term D'QC and the affine terms give the
feedback u_n = u_n + k_n + K_n (z_n - z_n^guess), the rollout of the nonlinear model gives the next guess,
and this repeats (iLQR / Gauss-Newton) until the controls change by less than a tolerance. The first
control is applied; the tracker re-solves every primitive step (receding horizon). Outputs are clipped
to the steering and acceleration limits; throttle chi in [-1, 1] is a / a_max (a >= 0) or a / decel_max.
"""

from __future__ import annotations

from typing import NamedTuple

import numba
import numpy as np

from ..config import TrackerConfig, VehicleConfig
from ..planning.lattice import ACCEL, CURVATURE, HEADING, SPEED, X, Y

N_STATE, N_INPUT, N_OUTPUT = 4, 2, 9


class Controls(NamedTuple):
    """Tracker outputs for a batch of AVs, each (N,)."""

    steer: np.ndarray
    """Front-wheel angle delta [rad], within +-max_steer."""
    accel: np.ndarray
    """Acceleration [m/s^2], within [-decel_max, accel_max]."""
    throttle: np.ndarray
    """chi in [-1, 1]: accel / accel_max when accelerating, accel / decel_max when braking."""
    iterations: np.ndarray
    """Re-linearisation passes used."""


class LqrTracker:
    """Batched output-tracking LQR; see the module docstring for the cost."""

    def __init__(self, config: TrackerConfig = TrackerConfig(), vehicle: VehicleConfig = VehicleConfig(),
                 step_length: float = 0.1):
        self.config = config
        self.vehicle = vehicle
        self.step_length = step_length
        self.Q = np.diag([config.position_weight] * 2 + [config.other_weight] * 7)
        self.R = np.diag([config.input_weight] * 2)
        self._params = np.array([step_length, vehicle.wheelbase, vehicle.max_steer, vehicle.max_accel,
                                 vehicle.max_decel, vehicle.max_speed])

    def track(self, state: np.ndarray, reference: np.ndarray) -> Controls:
        """Controls for the current step.

        Args:
            state: (N, 4) rear-axle x, y [m], heading [rad], speed [m/s].
            reference: (N, N^P + 1, TRAJECTORY_FIELDS) the planned trajectory from this step on.
        """
        y_ref, u_ref = reference_outputs(reference, self.vehicle.wheelbase)
        steer, accel, iterations = _track_batch(np.ascontiguousarray(state, dtype=np.float64), y_ref, u_ref,
                                                np.diag(self.Q).copy(), np.diag(self.R).copy(), self._params,
                                                self.config.iterations, self.config.tolerance)
        throttle = np.where(accel >= 0, accel / self.vehicle.max_accel, accel / self.vehicle.max_decel)
        return Controls(steer, accel, throttle, iterations)


def reference_outputs(reference: np.ndarray, wheelbase: float) -> tuple[np.ndarray, np.ndarray]:
    """(N, M, 9) outputs y* and (N, M, 2) nominal inputs u* of planned trajectory samples."""
    x, y, heading = reference[..., X], reference[..., Y], reference[..., HEADING]
    speed, accel, kappa = reference[..., SPEED], reference[..., ACCEL], reference[..., CURVATURE]
    omega = speed * kappa
    cos, sin = np.cos(heading), np.sin(heading)
    outputs = np.stack([x, y, heading, speed * cos, speed * sin, omega, accel * cos - speed * omega * sin,
                        accel * sin + speed * omega * cos, accel * kappa], axis=-1)
    inputs = np.stack([np.arctan(wheelbase * kappa), accel], axis=-1)
    return np.ascontiguousarray(outputs), np.ascontiguousarray(inputs)


def linearise(z: np.ndarray, u: np.ndarray, params: np.ndarray) -> tuple[np.ndarray, ...]:
    """A, B, C, D of the model and outputs at (z, u) (for tests: one state, one input)."""
    return _linearise(np.asarray(z, dtype=np.float64), np.asarray(u, dtype=np.float64), params)


def riccati_gains(A, B, C, D, Q, R, horizon: int) -> np.ndarray:
    """(horizon, 2, 4) feedback gains K_n (u = K z) of the time-invariant problem over `horizon` steps,
    with stage cost (Cz + Du)'Q(Cz + Du) + u'Ru and terminal cost (Cz)'Q(Cz) (no affine terms);
    Q and R diagonal."""
    A, B, C, D = (np.ascontiguousarray(m, dtype=np.float64) for m in (A, B, C, D))
    As = np.repeat(A[None], horizon, 0)
    Bs = np.repeat(B[None], horizon, 0)
    Cs = np.repeat(C[None], horizon + 1, 0)
    Ds = np.repeat(D[None], horizon + 1, 0)
    zeros_e = np.zeros((horizon + 1, N_OUTPUT))
    zeros_u = np.zeros((horizon, N_INPUT))
    K, _ = _backward(As, Bs, Cs, Ds, zeros_e, zeros_u, np.diag(Q).astype(np.float64),
                     np.diag(R).astype(np.float64))
    return K


# -- compiled kernels ------------------------------------------------------------------------------------
@numba.njit(cache=True, fastmath=True)
def _step(z, u, params):
    """The kinematic bicycle of vehicle.py for one state (speed kept in [0, v_max])."""
    dt, L, v_max = params[0], params[1], params[5]
    x, y, theta, v = z[0], z[1], z[2], z[3]
    a = u[1]
    v_end = min(max(v + a * dt, 0.0), v_max)
    change = v_end - v
    distance = v_end * dt - (change * change / (2.0 * a) if a != 0.0 else 0.0)
    turn = distance * np.tan(u[0]) / L
    half = 0.5 * turn
    chord = distance * (np.sin(half) / half if half != 0.0 else 1.0)
    out = np.empty(4)
    out[0] = x + chord * np.cos(theta + half)
    out[1] = y + chord * np.sin(theta + half)
    out[2] = theta + turn
    out[3] = v_end
    return out


@numba.njit(cache=True, fastmath=True)
def _outputs(z, u, params):
    L = params[1]
    theta, v = z[2], z[3]
    tan = np.tan(u[0])
    omega = v * tan / L
    c, s = np.cos(theta), np.sin(theta)
    out = np.empty(9)
    out[0], out[1], out[2] = z[0], z[1], theta
    out[3], out[4], out[5] = v * c, v * s, omega
    out[6] = u[1] * c - v * omega * s
    out[7] = u[1] * s + v * omega * c
    out[8] = u[1] * tan / L
    return out


@numba.njit(cache=True, fastmath=True)
def _linearise(z, u, params):
    """Analytic Jacobians of _step and _outputs (speed saturation ignored: the tracker then asks for
    accelerations that get clipped, rather than thinking it has no authority)."""
    dt, L = params[0], params[1]
    theta, v = z[2], z[3]
    delta, a = u[0], u[1]
    tan = np.tan(delta)
    sec2 = 1.0 + tan * tan
    distance = max(v * dt + 0.5 * a * dt * dt, 0.0)
    half = 0.5 * distance * tan / L
    if abs(half) > 1e-4:
        sinc = np.sin(half) / half
        dsinc = (half * np.cos(half) - np.sin(half)) / (half * half)
    else:
        sinc = 1.0 - half * half / 6.0
        dsinc = -half / 3.0
    chord = distance * sinc
    phi = theta + half
    cphi, sphi = np.cos(phi), np.sin(phi)
    # d(half)/d(distance), d(half)/d(delta); d(chord)/d(distance), d(chord)/d(delta)
    h_l = 0.5 * tan / L
    h_d = 0.5 * distance * sec2 / L
    c_l = sinc + distance * dsinc * h_l
    c_d = distance * dsinc * h_d
    A = np.eye(4)
    A[0, 2] = -chord * sphi
    A[1, 2] = chord * cphi
    # via distance: d(distance)/dv = dt
    A[0, 3] = (c_l * cphi - chord * sphi * h_l) * dt
    A[1, 3] = (c_l * sphi + chord * cphi * h_l) * dt
    A[2, 3] = 2.0 * h_l * dt
    B = np.zeros((4, 2))
    B[0, 0] = c_d * cphi - chord * sphi * h_d
    B[1, 0] = c_d * sphi + chord * cphi * h_d
    B[2, 0] = 2.0 * h_d
    l_a = 0.5 * dt * dt  # d(distance)/da
    B[0, 1] = (c_l * cphi - chord * sphi * h_l) * l_a
    B[1, 1] = (c_l * sphi + chord * cphi * h_l) * l_a
    B[2, 1] = 2.0 * h_l * l_a
    B[3, 1] = dt
    c, s = np.cos(theta), np.sin(theta)
    k = tan / L
    C = np.zeros((9, 4))
    C[0, 0] = C[1, 1] = C[2, 2] = 1.0
    C[3, 2], C[3, 3] = -v * s, c
    C[4, 2], C[4, 3] = v * c, s
    C[5, 3] = k
    C[6, 2], C[6, 3] = -a * s - v * v * k * c, -2.0 * v * k * s
    C[7, 2], C[7, 3] = a * c - v * v * k * s, 2.0 * v * k * c
    D = np.zeros((9, 2))
    D[5, 0] = v * sec2 / L
    D[6, 0], D[6, 1] = -v * v * sec2 / L * s, c
    D[7, 0], D[7, 1] = v * v * sec2 / L * c, s
    D[8, 0], D[8, 1] = a * sec2 / L, k
    return A, B, C, D


@numba.njit(cache=True, fastmath=True)
def _mul(a, b):
    """a @ b for small matrices, without a BLAS call (its overhead dwarfs 4 x 4 arithmetic)."""
    n, m, p = a.shape[0], a.shape[1], b.shape[1]
    out = np.zeros((n, p))
    for i in range(n):
        for k in range(m):
            aik = a[i, k]
            for j in range(p):
                out[i, j] += aik * b[k, j]
    return out


@numba.njit(cache=True, fastmath=True)
def _tmul(a, b):
    """a.T @ b for small matrices."""
    n, m, p = a.shape[1], a.shape[0], b.shape[1]
    out = np.zeros((n, p))
    for k in range(m):
        for i in range(n):
            aki = a[k, i]
            for j in range(p):
                out[i, j] += aki * b[k, j]
    return out


@numba.njit(cache=True, fastmath=True)
def _tvec(a, x):
    """a.T @ x."""
    out = np.zeros(a.shape[1])
    for k in range(a.shape[0]):
        for i in range(a.shape[1]):
            out[i] += a[k, i] * x[k]
    return out


@numba.njit(cache=True, fastmath=True)
def _vec(a, x):
    """a @ x."""
    out = np.zeros(a.shape[0])
    for i in range(a.shape[0]):
        for k in range(a.shape[1]):
            out[i] += a[i, k] * x[k]
    return out


@numba.njit(cache=True, fastmath=True)
def _backward(A, B, C, D, e, du, q, r):
    """Riccati difference equations with cross and affine terms, Q = diag(q), R = diag(r).

    Stage n: cost (e_n + C_n dz + D_n dv)' Q (...) + (du_n + dv)' R (...), dv the input correction;
    terminal: (e_N + C_N dz)' Q (...). Returns K (N, 2, 4) and k (N, 2): dv_n = k_n + K_n dz_n.
    """
    N = A.shape[0]
    QC = C[N] * q[:, None]
    Vzz = _tmul(C[N], QC)
    Vz = _tvec(C[N], q * e[N])
    K = np.empty((N, 2, 4))
    k = np.empty((N, 2))
    for n in range(N - 1, -1, -1):
        QC = C[n] * q[:, None]
        QD = D[n] * q[:, None]
        Qe = q * e[n]
        VA = _mul(Vzz, A[n])
        VB = _mul(Vzz, B[n])
        Qz = _tvec(C[n], Qe) + _tvec(A[n], Vz)
        Qu = _tvec(D[n], Qe) + r * du[n] + _tvec(B[n], Vz)
        Qzz = _tmul(C[n], QC) + _tmul(A[n], VA)
        Quu = _tmul(D[n], QD) + _tmul(B[n], VB)
        Quu[0, 0] += r[0]
        Quu[1, 1] += r[1]
        Quz = _tmul(D[n], QC) + _tmul(B[n], VA)
        det = Quu[0, 0] * Quu[1, 1] - Quu[0, 1] * Quu[1, 0]
        inv = np.empty((2, 2))
        inv[0, 0], inv[1, 1] = Quu[1, 1] / det, Quu[0, 0] / det
        inv[0, 1], inv[1, 0] = -Quu[0, 1] / det, -Quu[1, 0] / det
        Kn = -_mul(inv, Quz)
        kn = -_vec(inv, Qu)
        K[n] = Kn
        k[n] = kn
        QuuK = _mul(Quu, Kn)
        Vz = Qz + _tvec(Kn, _vec(Quu, kn)) + _tvec(Kn, Qu) + _tvec(Quz, kn)
        Vzz = Qzz + _tmul(Kn, QuuK) + _tmul(Kn, Quz) + _tmul(Quz, Kn)
        Vzz = 0.5 * (Vzz + Vzz.T)
    return K, k


@numba.njit(cache=True, fastmath=True)
def _clip_input(u, params):
    u[0] = min(max(u[0], -params[2]), params[2])
    u[1] = min(max(u[1], -params[4]), params[3])


@numba.njit(cache=True, fastmath=True)
def _wrap(angle):
    return (angle + np.pi) % (2.0 * np.pi) - np.pi


@numba.njit(cache=True, fastmath=True)
def _track_batch(state, y_ref, u_ref, q, r, params, iterations, tolerance):
    n_agents = state.shape[0]
    N = y_ref.shape[1] - 1
    steer = np.empty(n_agents)
    accel = np.empty(n_agents)
    used = np.zeros(n_agents, dtype=np.int64)
    for i in range(n_agents):
        # initial guess: the nominal inputs, rolled out from the current state
        u = u_ref[i, :N].copy()
        z = np.empty((N + 1, 4))
        z[0] = state[i]
        for n in range(N):
            _clip_input(u[n], params)
            z[n + 1] = _step(z[n], u[n], params)
        for it in range(iterations):
            A = np.empty((N, 4, 4))
            B = np.empty((N, 4, 2))
            C = np.empty((N + 1, 9, 4))
            D = np.empty((N + 1, 9, 2))
            e = np.empty((N + 1, 9))
            du = np.empty((N, 2))
            for n in range(N + 1):
                un = u[n] if n < N else u_ref[i, N]
                An, Bn, Cn, Dn = _linearise(z[n], un, params)
                if n < N:
                    A[n], B[n] = An, Bn
                    du[n] = un - u_ref[i, n]
                C[n], D[n] = Cn, Dn
                e[n] = _outputs(z[n], un, params) - y_ref[i, n]
                e[n, 2] = _wrap(e[n, 2])
            K, k = _backward(A, B, C, D, e, du, q, r)
            z_new = np.empty((N + 1, 4))
            z_new[0] = state[i]
            u_new = np.empty((N, 2))
            change = 0.0
            for n in range(N):
                u_new[n] = u[n] + k[n] + _vec(K[n], z_new[n] - z[n])
                _clip_input(u_new[n], params)
                change = max(change, np.max(np.abs(u_new[n] - u[n])))
                z_new[n + 1] = _step(z_new[n], u_new[n], params)
            u, z = u_new, z_new
            used[i] = it + 1
            if change < tolerance:
                break
        steer[i] = u[0, 0]
        accel[i] = u[0, 1]
    return steer, accel, used
