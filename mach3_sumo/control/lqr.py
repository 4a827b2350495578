"""LLL: a time-varying LQR tracker of the planned trajectory (paper §3.3), batched over AVs.

The paper weights the 9-vector s = (x, y, theta, x', y', theta', x'', y'', theta'') with
Q = diag(5 I2, 7 I7) and the inputs with R = 0.01 I2 (our defaults weight position by 1000 and heading
by 10000, see `TrackerConfig`). Our vehicle model (the kinematic bicycle of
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
from ..sim.vehicle import advance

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


class Params(NamedTuple):
    """The model's step and the vehicle's limits, as the kernels read them."""

    step: float
    """[s]"""
    wheelbase: float
    """L [m]."""
    max_steer: float
    """[rad]"""
    max_accel: float
    """[m/s^2]"""
    max_decel: float
    """[m/s^2], positive."""
    max_speed: float
    """[m/s]"""


class LqrTracker:
    """Batched output-tracking LQR; see the module docstring for the cost."""

    def __init__(
        self,
        config: TrackerConfig = TrackerConfig(),
        vehicle: VehicleConfig = VehicleConfig(),
        step_length: float = 0.1,
    ):
        self.config = config
        self.vehicle = vehicle
        self.step_length = step_length
        self.Q = np.diag([config.position_weight] * 2 + [config.heading_weight] + [config.other_weight] * 6)
        self.R = np.diag([config.steer_weight, config.input_weight])
        self._params = Params(
            *(
                float(value)
                for value in (
                    step_length,
                    vehicle.wheelbase,
                    vehicle.max_steer,
                    vehicle.max_accel,
                    vehicle.max_decel,
                    vehicle.max_speed,
                )
            )
        )

    def track(self, state: np.ndarray, reference: np.ndarray) -> Controls:
        """Controls for the current step.

        Args:
            state: (N, 4) rear-axle x, y [m], heading [rad], speed [m/s].
            reference: (N, N^P + 1, TRAJECTORY_FIELDS) the planned trajectory from this step on.
        """
        y_ref, u_ref = reference_outputs(reference, self.vehicle.wheelbase)
        steer, accel, iterations = _track_batch(
            np.ascontiguousarray(state, dtype=np.float64),
            y_ref,
            u_ref,
            np.diag(self.Q).copy(),
            np.diag(self.R).copy(),
            self._params,
            self.config.iterations,
            self.config.tolerance,
        )
        throttle = np.where(accel >= 0, accel / self.vehicle.max_accel, accel / self.vehicle.max_decel)
        return Controls(steer, accel, throttle, iterations)


def reference_outputs(reference: np.ndarray, wheelbase: float) -> tuple[np.ndarray, np.ndarray]:
    """(N, M, 9) outputs y* and (N, M, 2) nominal inputs u* of planned trajectory samples."""
    x, y, heading = reference[..., X], reference[..., Y], reference[..., HEADING]
    speed, accel, kappa = reference[..., SPEED], reference[..., ACCEL], reference[..., CURVATURE]
    omega = speed * kappa
    cos, sin = np.cos(heading), np.sin(heading)
    outputs = np.stack(
        [
            x,
            y,
            heading,
            speed * cos,
            speed * sin,
            omega,
            accel * cos - speed * omega * sin,
            accel * sin + speed * omega * cos,
            accel * kappa,
        ],
        axis=-1,
    )
    inputs = np.stack([np.arctan(wheelbase * kappa), accel], axis=-1)
    return np.ascontiguousarray(outputs), np.ascontiguousarray(inputs)


def linearise(z: np.ndarray, u: np.ndarray, params: Params) -> tuple[np.ndarray, ...]:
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
    K, _ = _backward(As, Bs, Cs, Ds, zeros_e, zeros_u, np.diag(Q).astype(np.float64), np.diag(R).astype(np.float64))
    return K


# -- compiled kernels ------------------------------------------------------------------------------------
@numba.njit(cache=True, error_model="numpy")
def _step_into(z, u, params, out):
    """The kinematic bicycle of vehicle.py for one state (inputs within limits), into `out`."""
    out[0], out[1], out[2], out[3] = advance(
        z[0], z[1], z[2], z[3], u[0], u[1], params.step, params.wheelbase, params.max_speed
    )


@numba.njit(cache=True, error_model="numpy")
def _outputs_into(z, u, params, out):
    L = params.wheelbase
    theta, v = z[2], z[3]
    tan = np.tan(u[0])
    omega = v * tan / L
    c, s = np.cos(theta), np.sin(theta)
    out[0], out[1], out[2] = z[0], z[1], theta
    out[3], out[4], out[5] = v * c, v * s, omega
    out[6] = u[1] * c - v * omega * s
    out[7] = u[1] * s + v * omega * c
    out[8] = u[1] * tan / L


@numba.njit(cache=True, error_model="numpy")
def _linearise_into(z, u, params, A, B, C, D):
    """Analytic Jacobians of _step and _outputs into A (4x4), B (4x2), C (9x4), D (9x2); entries that are
    structurally zero must be zero on entry (speed saturation is ignored: the tracker then asks for
    accelerations that get clipped, rather than thinking it has no authority)."""
    dt, L = params.step, params.wheelbase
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
    dx_l = c_l * cphi - chord * sphi * h_l  # d(x')/d(distance)
    dy_l = c_l * sphi + chord * cphi * h_l
    for i in range(4):
        A[i, i] = 1.0
    A[0, 2] = -chord * sphi
    A[1, 2] = chord * cphi
    A[0, 3], A[1, 3], A[2, 3] = dx_l * dt, dy_l * dt, 2.0 * h_l * dt  # d(distance)/dv = dt
    B[0, 0] = c_d * cphi - chord * sphi * h_d
    B[1, 0] = c_d * sphi + chord * cphi * h_d
    B[2, 0] = 2.0 * h_d
    l_a = 0.5 * dt * dt  # d(distance)/da
    B[0, 1], B[1, 1], B[2, 1], B[3, 1] = dx_l * l_a, dy_l * l_a, 2.0 * h_l * l_a, dt
    _output_jacobian_into(z, u, params, C, D)


@numba.njit(cache=True, error_model="numpy")
def _output_jacobian_into(z, u, params, C, D):
    """C = dg/dz and D = dg/du alone (the terminal stage has no dynamics)."""
    L = params.wheelbase
    theta, v = z[2], z[3]
    a = u[1]
    tan = np.tan(u[0])
    sec2 = 1.0 + tan * tan
    c, s = np.cos(theta), np.sin(theta)
    k = tan / L
    C[0, 0] = C[1, 1] = C[2, 2] = 1.0
    C[3, 2], C[3, 3] = -v * s, c
    C[4, 2], C[4, 3] = v * c, s
    C[5, 3] = k
    C[6, 2], C[6, 3] = -a * s - v * v * k * c, -2.0 * v * k * s
    C[7, 2], C[7, 3] = a * c - v * v * k * s, 2.0 * v * k * c
    D[5, 0] = v * sec2 / L
    D[6, 0], D[6, 1] = -v * v * sec2 / L * s, c
    D[7, 0], D[7, 1] = v * v * sec2 / L * c, s
    D[8, 0], D[8, 1] = a * sec2 / L, k


@numba.njit(cache=True, error_model="numpy")
def _linearise(z, u, params):
    A, B, C, D = np.zeros((4, 4)), np.zeros((4, 2)), np.zeros((9, 4)), np.zeros((9, 2))
    _linearise_into(z, u, params, A, B, C, D)
    return A, B, C, D


@numba.njit(cache=True, error_model="numpy")
def _backward(A, B, C, D, e, du, q, r):
    """Riccati difference equations with cross and affine terms, Q = diag(q), R = diag(r).

    Stage n: cost (e_n + C_n dz + D_n dv)' Q (...) + (du_n + dv)' R (...), dv the input correction;
    terminal: (e_N + C_N dz)' Q (...). Returns K (N, 2, 4) and k (N, 2): dv_n = k_n + K_n dz_n.
    """
    N = A.shape[0]
    K = np.empty((N, 2, 4))
    k = np.empty((N, 2))
    _backward_into(A, B, C, D, e, du, q, r, K, k)
    return K, k


@numba.njit(cache=True, error_model="numpy")
def _backward_into(A, B, C, D, e, du, q, r, K, k):
    """_backward writing K and k in place, with fixed-size scratch (no allocation per stage). Vectors are
    (size, 1) columns so that one product helper serves every term."""
    N = A.shape[0]
    Vzz = np.zeros((4, 4))
    Vz = np.zeros((4, 1))
    _add_products(Vzz, C[N], C[N], q)  # terminal cost: Vzz = C' Q C, Vz = C' Q e
    _add_products(Vz, C[N], e[N : N + 1].T, q)
    VA = np.empty((4, 4))
    VB = np.empty((4, 2))
    Qz = np.empty((4, 1))
    Qu = np.empty((2, 1))
    Qzz = np.empty((4, 4))
    Quu = np.empty((2, 2))
    Quz = np.empty((2, 4))
    for n in range(N - 1, -1, -1):
        An, Bn, Cn, Dn, en = A[n], B[n], C[n], D[n], e[n : n + 1].T
        VA[:] = 0.0  # VA = Vzz A, VB = Vzz B
        _add_products(VA, Vzz.T, An)
        VB[:] = 0.0
        _add_products(VB, Vzz.T, Bn)
        Qz[:] = 0.0  # Qz = C' Q e + A' Vz, Qzz = C' Q C + A' Vzz A
        _add_products(Qz, Cn, en, q)
        _add_products(Qz, An, Vz)
        Qzz[:] = 0.0
        _add_products(Qzz, Cn, Cn, q)
        _add_products(Qzz, An, VA)
        for i in range(2):  # Qu = R du + D' Q e + B' Vz, Quu = R + D' Q D + B' Vzz B, Quz = D' Q C + B' Vzz A
            Qu[i, 0] = r[i] * du[n, i]
            for j in range(2):
                Quu[i, j] = r[i] if i == j else 0.0
        _add_products(Qu, Dn, en, q)
        _add_products(Qu, Bn, Vz)
        _add_products(Quu, Dn, Dn, q)
        _add_products(Quu, Bn, VB)
        Quz[:] = 0.0
        _add_products(Quz, Dn, Cn, q)
        _add_products(Quz, Bn, VA)
        _gains_into(Quu, Quz, Qu, K[n], k[n])
        _value_into(Qz, Qzz, Qu, Quu, Quz, K[n], k[n], Vz, Vzz)


@numba.njit(cache=True, error_model="numpy", inline="always")
def _add_products(out, X, Y, q=None):
    """out += X' diag(q) Y, summed over the N_OUTPUT outputs (X, Y: C, D or e); with q None, out += X' Y over
    the N_STATE states (X: A, B or Vzz'). Each entry adds its terms one by one onto its value, m in order.
    Inlined, with the sums' lengths fixed, so that the compiler unrolls them as it did the loops written out."""
    for i in range(out.shape[0]):
        for j in range(out.shape[1]):
            acc = out[i, j]
            if q is None:
                for m in range(N_STATE):
                    acc += X[m, i] * Y[m, j]
            else:
                for m in range(N_OUTPUT):
                    acc += X[m, i] * q[m] * Y[m, j]
            out[i, j] = acc


@numba.njit(cache=True, error_model="numpy")
def _gains_into(Quu, Quz, Qu, Kn, kn):
    """Kn = -Quu^-1 Quz (2, 4) and kn = -Quu^-1 Qu (2,), Quu inverted in closed form."""
    det = Quu[0, 0] * Quu[1, 1] - Quu[0, 1] * Quu[1, 0]
    i00, i11, i01, i10 = Quu[1, 1] / det, Quu[0, 0] / det, -Quu[0, 1] / det, -Quu[1, 0] / det
    for j in range(4):
        Kn[0, j] = -(i00 * Quz[0, j] + i01 * Quz[1, j])
        Kn[1, j] = -(i10 * Quz[0, j] + i11 * Quz[1, j])
    kn[0] = -(i00 * Qu[0, 0] + i01 * Qu[1, 0])
    kn[1] = -(i10 * Qu[0, 0] + i11 * Qu[1, 0])


@numba.njit(cache=True, error_model="numpy")
def _value_into(Qz, Qzz, Qu, Quu, Quz, Kn, kn, Vz, Vzz):
    """The value of the stage before, into Vz (a (4, 1) column) and Vzz: Vz = Qz + K' Quu k + K' Qu + Quz' k,
    Vzz = Qzz + K' Quu K + K' Quz + Quz' K, symmetrised (the old Vz and Vzz are not read: Qz and Qzz hold
    them)."""
    quu_k0 = Quu[0, 0] * kn[0] + Quu[0, 1] * kn[1]
    quu_k1 = Quu[1, 0] * kn[0] + Quu[1, 1] * kn[1]
    for i in range(4):
        Vz[i, 0] = (
            Qz[i, 0]
            + Kn[0, i] * (quu_k0 + Qu[0, 0])
            + Kn[1, i] * (quu_k1 + Qu[1, 0])
            + Quz[0, i] * kn[0]
            + Quz[1, i] * kn[1]
        )
        quu_K0 = Quu[0, 0] * Kn[0, i] + Quu[0, 1] * Kn[1, i]
        quu_K1 = Quu[1, 0] * Kn[0, i] + Quu[1, 1] * Kn[1, i]
        for j in range(4):
            Vzz[j, i] = (
                Qzz[j, i]
                + Kn[0, j] * (quu_K0 + Quz[0, i])
                + Kn[1, j] * (quu_K1 + Quz[1, i])
                + Quz[0, j] * Kn[0, i]
                + Quz[1, j] * Kn[1, i]
            )
    for i in range(4):
        for j in range(i, 4):  # (a + b) / 2 is the same both ways round, so one sum serves both entries
            mean = 0.5 * (Vzz[i, j] + Vzz[j, i])
            Vzz[i, j] = mean
            Vzz[j, i] = mean


@numba.njit(cache=True, error_model="numpy")
def _clip_input(u, params):
    u[0] = min(max(u[0], -params.max_steer), params.max_steer)
    u[1] = min(max(u[1], -params.max_decel), params.max_accel)


@numba.njit(cache=True, error_model="numpy")
def _wrap(angle):
    return (angle + np.pi) % (2.0 * np.pi) - np.pi


@numba.njit(cache=True, error_model="numpy")
def _track_batch(state, y_ref, u_ref, q, r, params, iterations, tolerance):
    n_agents = state.shape[0]
    N = y_ref.shape[1] - 1
    steer = np.empty(n_agents)
    accel = np.empty(n_agents)
    used = np.zeros(n_agents, dtype=np.int64)
    # workspace shared by every agent; the Jacobians' structural zeros stay zero
    A = np.zeros((N, 4, 4))
    B = np.zeros((N, 4, 2))
    C = np.zeros((N + 1, 9, 4))
    D = np.zeros((N + 1, 9, 2))
    e = np.empty((N + 1, 9))
    du = np.empty((N, 2))
    K = np.empty((N, 2, 4))
    k = np.empty((N, 2))
    z = np.empty((N + 1, 4))
    z_new = np.empty((N + 1, 4))
    u = np.empty((N, 2))
    u_new = np.empty((N, 2))
    for i in range(n_agents):
        # initial guess: the nominal inputs, rolled out from the current state
        z[0] = state[i]
        for n in range(N):
            u[n] = u_ref[i, n]
            _clip_input(u[n], params)
            _step_into(z[n], u[n], params, z[n + 1])
        for it in range(iterations):
            for n in range(N + 1):
                un = u[n] if n < N else u_ref[i, N]
                if n < N:
                    _linearise_into(z[n], un, params, A[n], B[n], C[n], D[n])
                    du[n, 0] = un[0] - u_ref[i, n, 0]
                    du[n, 1] = un[1] - u_ref[i, n, 1]
                else:
                    _output_jacobian_into(z[n], un, params, C[n], D[n])
                _outputs_into(z[n], un, params, e[n])
                for m in range(9):
                    e[n, m] -= y_ref[i, n, m]
                e[n, 2] = _wrap(e[n, 2])
            _backward_into(A, B, C, D, e, du, q, r, K, k)
            z_new[0] = state[i]
            change = 0.0
            for n in range(N):
                for j in range(2):
                    acc = u[n, j] + k[n, j]
                    for m in range(4):
                        acc += K[n, j, m] * (z_new[n, m] - z[n, m])
                    u_new[n, j] = acc
                _clip_input(u_new[n], params)
                change = max(change, abs(u_new[n, 0] - u[n, 0]), abs(u_new[n, 1] - u[n, 1]))
                _step_into(z_new[n], u_new[n], params, z_new[n + 1])
            u[:] = u_new
            z[:] = z_new
            used[i] = it + 1
            if change < tolerance:
                break
        steer[i] = u[0, 0]
        accel[i] = u[0, 1]
    return steer, accel, used
