"""The arrivals of a demand: a seeded Poisson stream per approach and movement, one stream whichever others
a layout has, the same vehicles on two layouts of one junction, and turning counts checked against a layout."""

from __future__ import annotations

import numpy as np
import pytest

from mach3_sumo.sim.arrivals import ANY_MOVEMENT, demand_rates, draw_arrivals, place
from mach3_sumo.sim.network import Network, resolve_net


@pytest.fixture(scope="module")
def intersection():
    return Network(resolve_net("intersection"))


def test_arrivals_are_a_poisson_stream_of_the_rate():
    """600 veh/h for 10 h: 6000 expected, Poisson standard deviation 77.5; exponential gaps of mean 6 s."""
    arrivals = draw_arrivals({("E", ANY_MOVEMENT): 600.0, ("W", ANY_MOVEMENT): 0.0}, 36_000.0, seed=0)
    times = np.array([a.time for a in arrivals])
    assert abs(len(arrivals) - 6000) < 4 * 77.5 and {a.approach for a in arrivals} == {"E"}
    assert np.all(np.diff(times) >= 0) and 0 <= times[0] and times[-1] <= 36_000.0
    gaps = np.diff(times)
    assert np.mean(gaps) == pytest.approx(6.0, rel=0.05) and np.std(gaps) == pytest.approx(6.0, rel=0.1)
    assert draw_arrivals({("E", ""): 600.0}, 600.0, seed=3) == draw_arrivals({("E", ""): 600.0}, 600.0, seed=3)
    assert draw_arrivals({("E", ""): 600.0}, 600.0, seed=3) != draw_arrivals({("E", ""): 600.0}, 600.0, seed=4)


def test_one_stream_is_the_same_whichever_others_there_are():
    alone = draw_arrivals({("N", "left"): 300.0}, 900.0, seed=5)
    among = draw_arrivals({("N", "left"): 300.0, ("N", "through"): 600.0, ("E", ""): 900.0}, 900.0, seed=5)
    assert [a for a in among if (a.approach, a.movement) == ("N", "left")] == alone


def test_two_layouts_of_one_junction_get_the_same_vehicles(intersection):
    """The roundabout's approaches come from the same compass points with the same movements: every vehicle
    has the same id, time, approach, movement and kind on both; about the AV share are AVs."""
    roundabout = Network(resolve_net("roundabout"))
    arrivals = draw_arrivals(demand_rates(intersection, (600.0,)), 3600.0, seed=1)
    cross, ring = place(arrivals, intersection, 0.3), place(arrivals, roundabout, 0.3)
    same = ["id", "time_s", "kind", "direction", "movement"]
    assert cross[same].equals(ring[same]) and len(cross) > 2000
    assert (cross["kind"] == "av").mean() == pytest.approx(0.3, abs=0.03)
    assert all(vid.startswith(kind) for vid, kind in zip(cross["id"], cross["kind"], strict=True))
    # raising the AV share turns SUMO's drivers into AVs and keeps every AV an AV
    more = place(arrivals, intersection, 0.6)
    assert (more.loc[cross["kind"] == "av", "kind"] == "av").all()


def test_turning_counts_give_each_movement_its_rate(intersection):
    """N left 360 veh/h and E through 720 veh/h for 10 h: about 3600 and 7200 vehicles, on those routes."""
    rates = demand_rates(intersection, (), (("N", "left", 360.0), ("E", "through", 720.0)))
    placed = place(draw_arrivals(rates, 36_000.0, seed=2), intersection, 1.0)
    counts = placed.groupby(["direction", "movement"]).size()
    assert counts[("N", "left")] == pytest.approx(3600, abs=4 * 60) and len(counts) == 2
    assert counts[("E", "through")] == pytest.approx(7200, abs=4 * 85)
    assert set(placed.loc[placed["movement"] == "left", "route"]) == {3}  # r_N_in_E_out


def test_a_count_the_layout_lacks_is_refused_naming_its_line(intersection):
    with pytest.raises(ValueError, match=r"line 3 \(N,u,10\): intersection has no u movement from the N approach"):
        demand_rates(intersection, (), (("N", "left", 5.0), ("N", "u", 10.0)))
    with pytest.raises(ValueError, match=r"line 2 \(NE,left,5\): intersection has no left movement from the NE"):
        demand_rates(intersection, (), (("NE", "left", 5.0),))
