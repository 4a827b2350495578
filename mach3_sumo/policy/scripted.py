"""Policies that need no learning: SUMO's own driver models, a path tracker at v_max, and the scripted
HLLs `cruise` and `yield`.

Two kinds of policy (`policy.registry` names them):
* a primitive policy, `act(sim) -> (steer [rad], accel [m/s^2])` per slot every primitive step (`sumo`,
  `track`);
* an HLL, `macro_actions(observation, previous, world)` at every decision step: `observation` (M, 93) and
  `previous` (M, 2) macro-actions of the M deciding AVs, `world` a read-only `sim.view.WorldView` (its
  `slots` are those M AVs' slots). It returns (M, 2) macro-actions in [0, 1]^2, or (M, K, 2) alternatives
  in order of preference; the planner and tracker below it are the same for every HLL.
"""

from __future__ import annotations

import numpy as np

from ..geometry.collision import boxes_overlap
from ..sim.cosim import CoSimulation
from ..sim.view import WorldView


class SumoPolicy:
    """AVs driven by SUMO's car-following (Krauss) and lane-change (LC2013) models: the human-driver
    reference traffic engineers know. The co-simulation only observes and checks them."""

    name = "sumo"
    sumo_driven = True

    def act(self, sim: CoSimulation) -> tuple[None, None]:
        return None, None


class TrackPolicy:
    """Our vehicle model along the reference path at v_max, steered by pure pursuit; it ignores every
    other vehicle, so it collides at conflict points (by design: it exercises the co-simulation end to
    end before a planner exists).

    Pure pursuit: the rear axle aims at the path point `lookahead` ahead of its projection,
    delta = atan(2 L sin(alpha) / l), alpha the bearing of that point, l its distance.
    """

    name = "track"
    sumo_driven = False

    def __init__(self, min_lookahead: float = 4.0, lookahead_time: float = 0.6):
        self.min_lookahead = min_lookahead
        """Shortest look-ahead distance [m]."""
        self.lookahead_time = lookahead_time
        """Look-ahead distance per unit speed [s]."""

    def act(self, sim: CoSimulation) -> tuple[np.ndarray, np.ndarray]:
        lookahead = np.maximum(self.min_lookahead, self.lookahead_time * sim.speed)
        target, _ = sim.network.paths.to_cartesian(sim.route, sim.s + lookahead, np.zeros_like(sim.s))
        dx, dy = target[:, 0] - sim.x, target[:, 1] - sim.y
        bearing = np.arctan2(dy, dx) - sim.heading
        distance = np.maximum(np.hypot(dx, dy), 1e-6)
        steer = np.arctan2(2.0 * sim.vehicle.wheelbase * np.sin(bearing), distance)
        accel = np.full_like(sim.speed, sim.vehicle.max_accel)
        return steer, accel


LIGHT_DECEL = 3.0
"""Deceleration [m/s^2] at which `yield` starts asking for a stop at a red light's line."""
IN_THE_WAY_REACH = 15.0
"""How far along an AV's path [m] a vehicle inside a junction counts as standing in its way."""
SPEED_STEP = 3.0
"""Largest speed change [m/s] a scripted HLL asks of one plan: a quintic speed change over the longest
terminal time (3 s) peaks at 1.875 dv / T of acceleration, so +3 m/s needs 1.9 m/s^2 and leaves room for a
start that is still braking; asking
for v_max from standstill would have no feasible trajectory (WR)."""


def keep_lane(world: WorldView, speeds: list[np.ndarray]) -> np.ndarray:
    """(M, K, 2) keep-lane macro-actions for K target speeds [m/s] in order of preference."""
    u_nu = np.clip(np.stack(speeds, axis=1) / world.vehicle.max_speed, 0.0, 1.0)
    return np.stack([np.full_like(u_nu, 0.5), u_nu], axis=-1)


class CruiseHLL:
    """Keep the lane and drive at v_max: u = (0.5, 1), ramping up from low speeds (at most SPEED_STEP
    faster per plan); should that have no valid trajectory, hold the speed."""

    name = "cruise"

    def macro_actions(self, observation: np.ndarray, previous: np.ndarray, world: WorldView) -> np.ndarray:
        speed = world.speed[world.slots]
        return keep_lane(world, [speed + SPEED_STEP, speed])


class YieldHLL:
    """Keep the lane; slow down for a vehicle ahead, and give way at junctions by a first-come order.

    * Queue: stop (u_nu = 0) for a vehicle ahead in the lane closer than length + `gap` + `headway` v.
    * Junctions: every vehicle gets a key, its time to the entry of the next junction on its route
      (distance / max(speed, 1 m/s); 0 once inside), `minor_delay` later on a minor link (SUMO's link
      state: a roundabout's entries give way to the ring). Two vehicles conflict when, moving on at
      max(speed, `probe_speed`) (straight on, or an AV along its route), they would come within
      `clearance` m of each other within `horizon` s.
      The ego gives way to every conflicting vehicle with a smaller key (ties: lower slot first). One
      order for all, so the first vehicle always goes; a vehicle that others queue behind takes the
      earliest order among them, so a queue cannot wait on a vehicle that waits on a later one (every
      wait then points to an earlier order: no deadlock); so does an AV standing inside a junction in
      another AV's way (its body on the other's path), which that AV cannot pass before it moves.
      Background cars, whose route we do not know, get the time to the nearest junction area (counting
      them as always inside made AVs wait for every one of them: TR 72-79 % among 600 veh/h).
    * SUMO's drivers, when the planner sees the others (`WorldView.planner_sees_others`): no give-way
      order with them (SUMO's right-of-way table, the priority rule's stop line, and the planner's check
      settle it), and a SUMO car is a leader only while it stands ahead going the ego's way. With the
      paper's MLL, which sees nobody, they take part in the order and the queue as above.
    * Otherwise head for v_max as the cruise rule does; where a wish has no valid trajectory, settle for
      a gentler speed change.
    """

    name = "yield"

    def __init__(
        self,
        gap: float = 6.0,
        headway: float = 1.2,
        horizon: float = 3.0,
        clearance: float = 4.0,
        probe_speed: float = 4.0,
        leader_angle: float = 100.0,
        standing_speed: float = 0.5,
        minor_delay: float = 3.0,
    ):
        self.gap = gap
        """Distance kept to a vehicle ahead beyond one length at standstill [m]."""
        self.headway = headway
        """Time gap kept to a vehicle ahead [s]."""
        self.horizon = horizon
        """Look-ahead of the conflict prediction [s]."""
        self.clearance = clearance
        """Centre distance below which two predicted positions conflict [m]."""
        self.probe_speed = probe_speed
        """Least speed assumed in the prediction, so that standing vehicles see their conflicts [m/s]."""
        self.leader_angle = leader_angle
        """Inside a junction, largest heading difference [deg] of a vehicle ahead (also inside) that the ego
        queues behind when both stand."""
        self.standing_speed = standing_speed
        """Below this speed a vehicle stands [m/s]."""
        self.minor_delay = minor_delay
        """Added to the junction key of a vehicle approaching on a minor link [s]."""

    def _junction_keys(self, sim: WorldView, slots: np.ndarray) -> np.ndarray:
        """`time_to_junction` of each AV, `minor_delay` s later for an AV that enters the junction on a minor
        link (a roundabout's entry), so the major road goes first, as SUMO's drivers expect."""
        time, minor = self.time_to_junction(sim, slots)
        return time + np.where(minor & (time > 0), self.minor_delay, 0.0)

    @staticmethod
    def time_to_junction(sim: WorldView, slots: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Time [s] to the entry of the next junction on each AV's route, distance / max(speed, 1 m/s) (0
        inside, inf past the last), and whether the AV enters it on a minor link, (len(slots),) each."""
        distance, minor = sim.network.next_junction(sim.route[slots], sim.s[slots] + sim.vehicle.rear_to_front)
        return distance / np.maximum(sim.speed[slots], 1.0), minor

    @staticmethod
    def _lane_leaders(sim: WorldView, active: np.ndarray, limit: np.ndarray) -> np.ndarray:
        """(n, n) AV b leads AV a: b is ahead of a on a's lane or on a's next route lane, its rear axle less
        than limit[a] [m] ahead of a's along the lanes."""
        network = sim.network
        route, s = sim.route[active], sim.s[active]
        k = network.lane_on_path(route, s)
        lane_ids = network.route_lane_ids
        start = np.maximum(network.lane_start[route, k], 0.0)  # the table holds -inf for the first lane
        lane, position = lane_ids[route, k], s - start
        last = lane_ids.shape[1] - 1
        following = np.where(k < last, lane_ids[route, np.minimum(k + 1, last)], -1)
        remaining = np.where(k < last, network.lane_start[route, np.minimum(k + 1, last)] - s, np.inf)
        gap = np.where(
            lane[None] == lane[:, None],
            position[None] - position[:, None],
            np.where(
                (following[:, None] == lane[None]) & (following[:, None] >= 0),
                remaining[:, None] + position[None],
                -1.0,
            ),
        )
        return (gap > 0) & (gap < limit[:, None]) & ~np.eye(len(active), dtype=bool)

    @staticmethod
    def _in_the_way(sim: WorldView, active: np.ndarray, centre, heading, inside: np.ndarray) -> np.ndarray:
        """(n, n) AV b's way is blocked by AV a (inside a junction, `inside`) at [b, a], as `leads` has its
        leaders: a's body (box `centre` (n, 2) [m], `heading` (n,) [rad]) overlaps b's body moved along b's
        reference path (keeping its offset) up to IN_THE_WAY_REACH m ahead. Pairs each in the other's way
        are left out: neither can go first."""
        n, paths, vehicle = len(active), sim.network.paths, sim.vehicle
        ahead = vehicle.rear_to_centre + np.arange(0.0, IN_THE_WAY_REACH + 0.5, 1.0)
        route, s, d = sim.route[active], sim.s[active], sim.d[active]
        arc = np.minimum(s[:, None] + ahead[None], paths.length[route][:, None])
        xy, path_heading = paths.to_cartesian(np.repeat(route, len(ahead)), arc.ravel(), np.repeat(d, len(ahead)))
        half_length, half_width = vehicle.length / 2.0, vehicle.width / 2.0
        overlap = boxes_overlap(
            centre[:, None, None],
            heading[:, None, None],
            half_length,
            half_width,
            xy.reshape(1, n, len(ahead), 2),
            path_heading.reshape(1, n, len(ahead)),
            half_length,
            half_width,
        )
        blocked = (np.any(overlap, axis=2) & inside[:, None] & ~np.eye(n, dtype=bool)).T
        return blocked & ~blocked.T

    @staticmethod
    def _predict(sim: WorldView, active: np.ndarray, centre, heading, probe, times) -> tuple[np.ndarray, np.ndarray]:
        """Two predictions of the body centres [m] at `times` [s], (vehicles, times, 2) each, every vehicle
        at its probe speed [m/s]: all straight on, and the AVs along their own reference paths (keeping
        their offsets from them; background cars, whose routes we do not know, straight on). A conflict in
        either counts: straight on alone missed the conflict of an AV turning left across the oncoming
        lanes until it was in them (most of the collisions on a T junction), along the paths alone missed
        the roundabout's (CR 4 -> 18 % over 20 seeds)."""
        paths, n = sim.network.paths, len(active)
        velocity = probe[:, None] * np.stack([np.cos(heading), np.sin(heading)], -1)
        straight = centre[:, None] + times[None, :, None] * velocity[:, None]
        route, s, d = sim.route[active], sim.s[active], sim.d[active]
        ahead = np.minimum(s[:, None] + probe[:n, None] * times[None], paths.length[route][:, None])
        xy, path_heading = paths.to_cartesian(np.repeat(route, len(times)), ahead.ravel(), np.repeat(d, len(times)))
        rear_to_centre = sim.vehicle.rear_to_centre
        along = xy + rear_to_centre * np.column_stack([np.cos(path_heading), np.sin(path_heading)])
        return straight, np.concatenate([along.reshape(n, len(times), 2), straight[n:]])

    def macro_actions(self, observation: np.ndarray, previous: np.ndarray, world: WorldView) -> np.ndarray:
        return self.decide(world)[1]

    def decide(self, world: WorldView) -> tuple[np.ndarray, np.ndarray]:
        """For the deciding AVs of `world`: which it holds back (M,) bool (queueing, giving way, or stopping
        for a light) and its macro-actions (M, 4, 2), alternatives in order of preference."""
        sim, slots = world, world.slots
        active = np.flatnonzero(sim.active)
        centres = sim.box_centres()
        centre = np.concatenate([centres[active], sim.background_pose[:, :2]])
        heading = np.concatenate([sim.heading[active], sim.background_pose[:, 2]])
        speed = np.concatenate([sim.speed[active], sim.background_pose[:, 3]])
        rank = np.concatenate([active, np.full(len(sim.background_pose), -1)])
        # background cars: route unknown, so the time to the nearest junction area (0 inside one)
        background_key = sim.network.distance_to_junction_area(sim.background_pose[:, :2]) / np.maximum(
            sim.background_pose[:, 3], 1.0
        )
        key = np.concatenate([self._junction_keys(sim, active), background_key])
        ego_index = np.searchsorted(active, slots)  # rows of the deciding AVs among all vehicles
        ego_key = key[ego_index]
        same = slots[:, None] == rank[None]
        # queue behind a vehicle ahead in the lane: leads[a, b], b is a's leader (every vehicle, every other)
        rel = centre[None] - centre[:, None]
        cos, sin = np.cos(heading)[:, None], np.sin(heading)[:, None]
        ahead = rel[..., 0] * cos + rel[..., 1] * sin
        beside = -rel[..., 0] * sin + rel[..., 1] * cos
        limit = sim.vehicle.length + self.gap + self.headway * speed[:, None]
        # Two cars standing inside a junction across each other's path are a conflict, ordered below, not
        # leaders: queueing behind each other locked AVs that had both entered the junction.
        along = np.cos(heading[None] - heading[:, None]) > np.cos(np.radians(self.leader_angle))
        standing = speed < self.standing_speed
        crossing_inside = ~along & (key[:, None] == 0) & (key[None] == 0) & standing[:, None] & standing[None]
        leads = ~np.eye(len(centre), dtype=bool) & ~crossing_inside & (ahead > 0) & (ahead < limit)
        leads &= np.abs(beside) < 2.0
        n = len(active)
        if sim.planner_sees_others:  # a SUMO car leads when it stands ahead going our way (moving, the planner
            # follows it; straight ahead of an AV on a roundabout's ring stands the car that waits at the next
            # entry for the ring: each waited for the other)
            leads[:, n:] &= along[:, n:] & standing[None, n:]
        # ... and, among AVs, a leader along the lanes themselves: round a tight bend a car 5 m ahead in
        # the same lane is 2 m to the side of the straight line
        leads[:n, :n] |= self._lane_leaders(sim, active, limit[:n, 0]) & ~crossing_inside[:n, :n]
        blocked = np.any(leads[ego_index], axis=1)
        # a light to stop for, within the comfortable braking distance (+ 2 m): ask for the stop (farther
        # off, the planner keeps behind the line by itself and draws up to it)
        to_line = sim.stop_line[slots] - sim.s[slots]
        blocked |= to_line < sim.speed[slots] ** 2 / (2.0 * LIGHT_DECEL) + 2.0
        # junction conflicts, first come first served: the order is (key, slot); an AV that AVs queue
        # behind goes just before the earliest of them (priority inheritance: whoever stands in the way of
        # an AV goes first), or a queue behind a vehicle that gives way to a later one would wait for
        # ever. Background cars pass no order on (a SUMO car following an AV would otherwise put it before
        # everyone); what ties is left falls to the vehicles' own order.
        base = key + 1e-6 * rank
        # ... and so does one standing in another's way inside a junction: a left turn that stopped with its
        # nose in the oncoming lane waited for the oncoming AV that waited in front of it (a gridlock)
        passes = leads[:n, :n] | self._in_the_way(sim, active, centre[:n], heading[:n], key[:n] == 0)
        order = base.copy()
        for _ in range(n):
            ahead_of_followers = np.min(np.where(passes, order[:n, None], np.inf), axis=0) - 1e-9
            inherited = np.minimum(order[:n], ahead_of_followers)
            if np.array_equal(inherited, order[:n]):
                break
            order[:n] = inherited
        order = order + 1e-12 * np.argsort(np.argsort(base))
        probe = np.maximum(speed, self.probe_speed)
        times = np.linspace(0.0, self.horizon, 16)
        near = np.zeros(same.shape, dtype=bool)
        for predicted in self._predict(sim, active, centre, heading, probe, times):
            ego_path = predicted[ego_index][:, None]
            near |= np.min(np.linalg.norm(ego_path - predicted[None], axis=-1), axis=2) < self.clearance
        conflict = ~same & near
        # at a light that lets the ego go, those standing outside the junction (at their red) have no say;
        # at a priority green (SUMO's G) no standing vehicle has: one waiting inside the junction (a left
        # turn on a permissive green) waits for the ego, and giving way to it locks both
        go_light = np.isfinite(sim.signal_ahead[slots]) & ~np.isfinite(sim.stop_line[slots])
        standing_now = speed < self.standing_speed
        waiting = standing_now & (key > 0)
        conflict &= ~(go_light[:, None] & waiting[None, :])
        conflict &= ~(sim.signal_priority[slots][:, None] & standing_now[None, :])
        if sim.signalised:  # a SUMO driver standing at a signalised junction waits for its light or for us
            conflict[:, n:] &= ~standing_now[None, n:]
        if sim.planner_sees_others:  # SUMO's drivers: SUMO's right-of-way table (`sim.priority`) and the planner
            conflict[:, n:] = False
        before = order[None] < order[ego_index][:, None]
        give_way = np.any(conflict & before & np.isfinite(ego_key)[:, None], axis=1)
        speed_now = sim.speed[slots]
        go = keep_lane(sim, [speed_now + SPEED_STEP, speed_now, speed_now - SPEED_STEP, 0.0 * speed_now])
        stop = keep_lane(sim, [0.0 * speed_now, speed_now - SPEED_STEP, speed_now, speed_now])
        holds = blocked | give_way
        return holds, np.where(holds[:, None, None], stop, go)
