"""`mach3-sumo attach`: join a user's running SUMO as one more TraCI client and drive some of its vehicles.

The user starts their scenario with `sumo -c scenario.sumocfg --remote-port PORT --num-clients K` (and their
own TraCI clients, or sumo-gui); we join with client order `order` (SUMO serves its clients by order in
every step and advances when every client has stepped). From then on the vehicles that depart with the
AV vType (or a seeded share of the passenger cars) are ours (`takeover.TakeOver`); the vehicles already
driving when we join stay SUMO's.

The tables of `evaluate` (vehicles.csv, episodes.csv with one row for the run, summary.csv, run.json) and
humans.csv (the trips of SUMO's own drivers: travel time, time loss, waiting time) are rewritten
atomically whenever AVs end, and once more when the run stops, with every AV taken over (those still
driving as unfinished), so nothing is lost whenever the run stops: after `steps` SUMO steps,
when SUMO's simulation ends (no vehicles left or its end time reached: we do not step past it), on Ctrl-C,
or when SUMO goes away (one line, exit 2, and the tables of what ran).

`Attachment` is the same for a user's own TraCI script: create it on their connection, call `step()` after
each of their `simulationStep()` calls.
"""

from __future__ import annotations

import dataclasses
import shutil
import threading
from pathlib import Path

import pandas as pd

from ..config import Config, ConfigError
from ..env.arrays import Mach3ArrayEnv
from ..episodes import hll_step
from ..io import atomic_write_text
from ..policy.registry import is_hierarchical
from ..results.provenance import provenance
from ..results.writer import ResultWriter
from ..sim.bridge import BridgeError, SumoBridge
from ..sim.records import VehicleRecord
from ..sim.scenario import read_scenario, substeps
from ..sim.takeover import TakeOver

HUMAN_COLUMNS = ("vehicle_id", "depart", "arrival", "travel_time", "time_loss", "waiting_time")
"""humans.csv: each of SUMO's drivers that arrived while we were attached (times [s])."""
MIN_TRACI_API = 22
"""Oldest TraCI API version (SUMO's `getVersion`) tested: SUMO 1.28's."""


class SumoWentAway(BridgeError):
    """SUMO closed the connection before its simulation ended (it died, or its user stopped it)."""


class Attachment:
    """Our AVs in a SUMO that someone else runs, one of our steps after another.

    Args:
        config: the scenario as for `evaluate --sumocfg` (`sim.sumocfg` for the network and routes, or
            `sim.net` alone; `av_type` or `av_share`).
        policy: the HLL (or `sumo`) that drives the chosen vehicles.
        bridge: a bridge already attached to the running SUMO (`SumoBridge.attach`).
        seed: seeds the choice of `av_share`'s cars.
    Raises:
        ConfigError: the server's TraCI API is older than MIN_TRACI_API, or its step length is not a whole
            multiple of ours (one line each).
    """

    def __init__(
        self,
        config: Config,
        policy,
        bridge: SumoBridge,
        seed: int = 0,
        av_type: str | None = None,
        av_share: float | None = None,
    ):
        api, version = bridge.api_version()
        if api < MIN_TRACI_API:
            raise ConfigError(
                f"SUMO at the port speaks TraCI API {api} ({version}); this tool needs {MIN_TRACI_API} or newer"
            )
        self.policy = policy
        self.hierarchical = is_hierarchical(policy)
        if av_type is None and av_share is None:
            av_type = config.sim.av_type
            av_share = None if av_type is not None else config.sim.av_share
        scenario = read_scenario(config.sim.sumocfg) if config.sim.sumocfg is not None else None
        sumo_driven = not self.hierarchical and policy.sumo_driven
        self.sim = TakeOver(config.sim, scenario, av_type, av_share, sumo_driven, bridge=bridge, attached=True)
        if self.hierarchical:
            self.env = Mach3ArrayEnv(config, sim=self.sim)
            self.decision = self.env.reset(seed)
        else:
            self.env = None
            self.sim.reset(seed)
        self.records: list[VehicleRecord] = []

    @property
    def done(self) -> bool:
        """SUMO's simulation is over (or the configured number of our steps is reached)."""
        return self.sim.done

    def step(self) -> list[VehicleRecord]:
        """Run up to the end of the next SUMO step (one planning interval of ours at a time); the records
        of the AVs that ended in it."""
        ended: list[VehicleRecord] = []
        target = self.sim.step_count + self.sim.substeps  # (checked and set by TakeOver.reset)
        while self.sim.step_count < target and not self.sim.done:
            if self.hierarchical:
                interval, self.decision = hll_step(self.env, self.policy, self.decision)
                ended += interval.records
            else:
                ended += self.sim.step(*self.policy.act(self.sim))
        self.records += ended
        return ended

    def close(self) -> None:
        """Leave SUMO (it goes on for its other clients)."""
        self.sim.bridge.close()


class Follower:
    """Our AVs in a user's own TraCI script, which steps SUMO itself: create it on their connection (after
    `traci.start` or `traci.init`), and call `step()` right after each of their `simulationStep()` calls.

        follower = Follower(config, make_policy("yield"), traci.getConnection())
        while traci.simulation.getMinExpectedNumber() > 0:
            traci.simulationStep()
            ended = follower.step()  # KPI records of the AVs that ended in that step

    Our side runs in a thread of its own that hands the connection back and forth with the script (never
    both at once): `step()` lets it read what SUMO's step did, plan, track and move the AVs for the next step,
    and returns when it is done. An error on our side is raised by the `step()` that meets it.
    """

    def __init__(
        self,
        config: Config,
        policy,
        connection,
        seed: int = 0,
        av_type: str | None = None,
        av_share: float | None = None,
    ):
        self.bridge = SumoBridge.on(connection)
        self._ours, self._theirs = threading.Event(), threading.Event()
        self._error: BaseException | None = None
        self._ended: list[VehicleRecord] = []
        self.records: list[VehicleRecord] = []
        self.finished = False
        self.bridge.advance = self._wait_for_their_step
        self.attachment: Attachment | None = None
        self._thread = threading.Thread(target=self._run, args=(config, policy, seed, av_type, av_share), daemon=True)
        self._thread.start()
        self._ours.wait()  # our moves for their first step are issued
        self._raise()

    def _wait_for_their_step(self) -> None:
        self._ours.set()
        self._theirs.wait()
        self._theirs.clear()

    def _run(self, config: Config, policy, seed: int, av_type: str | None, av_share: float | None) -> None:
        try:
            self.attachment = Attachment(config, policy, self.bridge, seed, av_type, av_share)
            while not self.attachment.done:
                ended = self.attachment.step()  # (the script takes `_ended` while this waits for its step)
                self._ended += ended
        except BaseException as error:  # noqa: BLE001 - handed to the script's next step()
            self._error = error
        finally:
            self.finished = True
            self._ours.set()

    def step(self) -> list[VehicleRecord]:
        """After one of their SUMO steps: our side's turn; the records of the AVs that ended since."""
        if not self.finished:
            self._ours.clear()
            self._theirs.set()
            self._ours.wait()
        self._raise()
        ended, self._ended = self._ended, []
        self.records += ended
        return ended

    def _raise(self) -> None:
        if self._error is not None:
            error, self._error = self._error, None
            raise error


def attach(
    config: Config,
    policy,
    policy_name: str,
    checkpoint: str | None,
    port: int,
    host: str,
    order: int,
    sumo_steps: int | None,
    out: Path,
    seed: int = 0,
    overwrite: bool = False,
    av_type: str | None = None,
    av_share: float | None = None,
) -> ResultWriter:
    """Join SUMO at host:port as client `order`, drive for `sumo_steps` of its steps (None: until its
    simulation ends), and keep the tables in `out` up to date; return the writer (its summary)."""
    bridge = SumoBridge("traci")
    made = not out.exists()
    writer = ResultWriter(
        out,
        meta={"network": Path(config.sim.net).stem.removesuffix(".net"), "policy": policy_name, "agents": 0},
        identity={"command": "attach", "policy": policy_name, "config": dataclasses.asdict(config)},
        mode="overwrite" if overwrite else "new",
        provenance={**provenance(Path(config.sim.net), checkpoint), "port": port, "host": host, "seed": seed},
        begin=False,  # a SUMO that does not answer leaves an overwritten run's tables as they were
    )
    try:
        bridge.attach(port, host, order)
    except BridgeError:
        if made:  # nothing ran: leave no folder behind
            shutil.rmtree(out, ignore_errors=True)
        raise
    writer.begin()
    try:
        step_length = bridge.step_length
        n = substeps(step_length, config.sim.step_length)
        cap = (sumo_steps or 10**9) * n
        config = dataclasses.replace(config, sim=dataclasses.replace(config.sim, max_episode_steps=cap, horizon=1))
        attachment = Attachment(config, policy, bridge, seed, av_type, av_share)
        sim = attachment.sim
        writer.meta["agents"] = sim.n_agents  # the AV slots, as in evaluate's tables (known once attached)
        extra = {"sumo_step_length": step_length}

        def save() -> None:  # every AV taken over: those still driving as unfinished
            humans = pd.DataFrame(sim.human_trips, columns=list(HUMAN_COLUMNS))
            atomic_write_text(out / "humans.csv", humans.to_csv(index=False))
            records = attachment.records + sim.driving_records()
            writer.set_episode(0, seed, records, sim.step_count, {**extra, **sim.takeover_counts()})

        try:
            while not attachment.done:
                if attachment.step():
                    save()
        except BridgeError as error:
            what_ran = "the tables hold what ran"
            raise SumoWentAway(f"SUMO went away at our step {sim.step_count}: {error} ({what_ran})") from None
        finally:
            save()
    finally:
        bridge.close()
    return writer
