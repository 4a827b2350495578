"""Approach directions and turning movements on the bundled networks, read off their layouts by hand."""

from __future__ import annotations

import pytest

from mach3_sumo.sim.movements import approach_direction, movement
from mach3_sumo.sim.network import Network, resolve_net


@pytest.mark.parametrize("name", ["intersection", "roundabout"])
def test_entries_are_named_by_the_side_their_traffic_comes_from(name):
    """E_in runs from x = 150 to x = 11 (heading west): traffic from the east; N_in heads south: north."""
    net = Network(resolve_net(name)).net
    assert {edge: approach_direction(net, edge) for edge in ("E_in", "N_in", "S_in", "W_in")} == {
        "E_in": "E", "N_in": "N", "S_in": "S", "W_in": "W",
    }  # fmt: skip


@pytest.mark.parametrize("name", ["intersection", "roundabout"])
def test_turns_from_the_east_approach(name):
    """Heading west from the east (right-hand traffic): north is a right turn, south a left, west straight
    through, back east a u-turn; the roundabout's ring in between does not change the movement."""
    net = Network(resolve_net(name)).net
    turns = {exit_edge: movement(net, "E_in", exit_edge) for exit_edge in ("N_out", "S_out", "W_out", "E_out")}
    assert turns == {"N_out": "right", "S_out": "left", "W_out": "through", "E_out": "u"}
