"""The replay buffer of whole planning intervals: adding, the ring wrapping round, sampling (shapes, masks,
only filled rows), and the atomic save/load round trip, with every value worked out by hand."""

from __future__ import annotations

import numpy as np
import pytest

from mach3_sumo.env.arrays import Interval
from mach3_sumo.env.observation import OBSERVATION_SIZE, STATE_SIZE
from mach3_sumo.learning.buffer import IntervalBatch, IntervalBuffer

SLOTS = 3


def interval(k: int) -> Interval:
    """Interval number k: slot j holds values made of k and j; slot 1 is empty (did not act) in odd k, and
    slot 2 ended by a collision (terminated) in every third k."""
    acted = np.array([True, k % 2 == 0, True])
    slot = np.arange(SLOTS)
    return Interval(
        acted=acted,
        vehicle=np.array([f"av{k}_{j}" for j in slot]),
        macro_action=np.column_stack([np.full(SLOTS, k / 10), slot / 10]),
        reward=(k + slot / 10) * acted,
        global_reward=np.full(SLOTS, -k) * acted,
        steps=np.full(SLOTS, 4) * acted,
        outcome=np.zeros(SLOTS, int),
        terminated=np.array([False, False, k % 3 == 0]),
        truncated=np.zeros(SLOTS, bool),
        final_observation=np.repeat((100.0 * k + 1 + slot)[:, None], OBSERVATION_SIZE, axis=1),
        final_state=np.repeat((100.0 * k + 2 + slot)[:, None], STATE_SIZE, axis=1),
        records=[],
    )


def observation(k: int) -> np.ndarray:
    return np.repeat((100.0 * k + np.arange(SLOTS))[:, None], OBSERVATION_SIZE, axis=1)


def state(k: int) -> np.ndarray:
    return np.repeat((100.0 * k + 50 + np.arange(SLOTS))[:, None], STATE_SIZE, axis=1)


def guide(k: int) -> np.ndarray:
    return np.full((SLOTS, 2), 0.25 * (k % 4))


def filled(capacity: int, count: int, with_guide: bool = True) -> IntervalBuffer:
    buffer = IntervalBuffer(capacity, SLOTS)
    for k in range(count):
        buffer.add(observation(k), state(k), interval(k), guide(k) if with_guide else None)
    return buffer


def assert_row(buffer: IntervalBuffer, row: int, k: int, guided: bool = True) -> None:
    """Row `row` of the buffer holds interval k."""
    np.testing.assert_array_equal(buffer.observation[row], observation(k))
    np.testing.assert_array_equal(buffer.state[row], state(k))
    np.testing.assert_allclose(buffer.action[row], [[k / 10, 0.0], [k / 10, 0.1], [k / 10, 0.2]], rtol=1e-6)
    np.testing.assert_array_equal(buffer.mask[row], [True, k % 2 == 0, True])
    second = (k + 0.1) if k % 2 == 0 else 0.0
    np.testing.assert_allclose(buffer.reward[row], [k, second, k + 0.2], rtol=1e-6)
    np.testing.assert_array_equal(buffer.global_reward[row], [-k, -k if k % 2 == 0 else 0, -k])
    np.testing.assert_array_equal(buffer.next_observation[row][:, 0], [100 * k + 1, 100 * k + 2, 100 * k + 3])
    np.testing.assert_array_equal(buffer.next_state[row][:, -1], [100 * k + 2, 100 * k + 3, 100 * k + 4])
    np.testing.assert_array_equal(buffer.terminal[row], [0.0, 0.0, 1.0 if k % 3 == 0 else 0.0])
    np.testing.assert_array_equal(buffer.guide_action[row], guide(k) if guided else np.zeros((SLOTS, 2)))


def test_an_empty_buffer_holds_zeros_of_the_right_shapes_and_types():
    buffer = IntervalBuffer(4, SLOTS)
    assert (buffer.size, buffer.position) == (0, 0)
    assert buffer.observation.shape == buffer.next_observation.shape == (4, SLOTS, 93) == (4, SLOTS, OBSERVATION_SIZE)
    assert buffer.state.shape == buffer.next_state.shape == (4, SLOTS, 9) == (4, SLOTS, STATE_SIZE)
    assert buffer.action.shape == buffer.guide_action.shape == (4, SLOTS, 2)
    for name in ("mask", "reward", "global_reward", "terminal"):
        assert getattr(buffer, name).shape == (4, SLOTS), name
    assert buffer.mask.dtype == bool and not buffer.mask.any()
    for name in IntervalBuffer.FIELDS:
        if name != "mask":
            assert getattr(buffer, name).dtype == np.float32 and not getattr(buffer, name).any(), name
    assert IntervalBuffer.FIELDS == IntervalBatch._fields


def test_adding_intervals_fills_the_rows_in_order():
    buffer = filled(4, 2)
    assert (buffer.size, buffer.position) == (2, 2)
    assert_row(buffer, 0, 0)
    assert_row(buffer, 1, 1)
    assert not buffer.observation[2:].any() and not buffer.mask[2:].any()  # rows not yet written
    buffer.add(observation(2), state(2), interval(2))  # no guide: zeros
    assert (buffer.size, buffer.position) == (3, 3)
    assert_row(buffer, 2, 2, guided=False)


def test_the_ring_wraps_round_overwriting_the_oldest_intervals():
    """Capacity 3, intervals 0..6: rows 0, 1, 2 hold 6, 4, 5 (7 = 2 x 3 + 1 adds: the next write goes to
    row 1), the size stays 3; interval 6 came without a guide, so row 0 lost interval 3's guide."""
    buffer = IntervalBuffer(3, SLOTS)
    for k in range(6):
        buffer.add(observation(k), state(k), interval(k), guide(k))
        assert (buffer.size, buffer.position) == (min(k + 1, 3), (k + 1) % 3)
    buffer.add(observation(6), state(6), interval(6))
    assert (buffer.size, buffer.position) == (3, 1)
    assert_row(buffer, 0, 6, guided=False)
    assert_row(buffer, 1, 4)
    assert_row(buffer, 2, 5)


def test_sampling_gives_whole_intervals_of_the_filled_rows_only():
    buffer = filled(5, 3)  # rows 3 and 4 empty
    batch = buffer.sample(200, np.random.default_rng(7))
    assert isinstance(batch, IntervalBatch)
    assert batch.observation.shape == batch.next_observation.shape == (200, SLOTS, OBSERVATION_SIZE)
    assert batch.state.shape == batch.next_state.shape == (200, SLOTS, STATE_SIZE)
    assert batch.action.shape == batch.guide_action.shape == (200, SLOTS, 2)
    assert batch.mask.shape == batch.reward.shape == batch.global_reward.shape == batch.terminal.shape == (200, SLOTS)
    assert batch.mask.dtype == bool and batch.observation.dtype == np.float32
    rows = np.random.default_rng(7).integers(0, 3, 200)  # the draws of `sample`: uniform over the 3 filled rows
    assert set(rows.tolist()) == {0, 1, 2}
    # every sampled interval is one stored row, all its fields together (interval k: observation 100 k + j)
    k = (batch.observation[:, 0, 0] / 100).astype(int)
    np.testing.assert_array_equal(k, rows)
    np.testing.assert_array_equal(batch.mask, [[True, r % 2 == 0, True] for r in rows])
    np.testing.assert_allclose(batch.reward[:, 0], rows)
    np.testing.assert_array_equal(batch.terminal[:, 2], (rows % 3 == 0).astype(np.float32))
    np.testing.assert_array_equal(batch.next_state[:, 1, 0], 100 * rows + 3)
    np.testing.assert_array_equal(batch.guide_action[:, 0, 0], 0.25 * (rows % 4))
    batch.reward[:] = 99.0  # a sample is a copy: the buffer keeps its values
    assert buffer.reward.max() < 3


def test_save_and_load_give_back_the_same_buffer_and_its_tag(tmp_path):
    """A wrapped buffer (capacity 4, intervals 0..5: rows 4, 5, 2, 3, next write at row 2) written and read
    into a new buffer of the same size: the same rows, size and position, and both go on alike."""
    buffer = filled(4, 6)
    path = tmp_path / "replay.npz"
    buffer.save(path, tag=1234)
    with np.load(path) as data:
        assert (int(data["size"]), int(data["position"]), int(data["tag"])) == (4, 2, 1234)
        assert set(data.files) == {"size", "position", "tag", *IntervalBuffer.FIELDS}
    loaded = IntervalBuffer(4, SLOTS)
    assert loaded.load(path) == 1234
    assert (loaded.size, loaded.position) == (4, 2)
    for row, k in enumerate([4, 5, 2, 3]):
        assert_row(loaded, row, k)
    for each in (buffer, loaded):
        each.add(observation(6), state(6), interval(6), guide(6))
    assert_row(loaded, 2, 6)
    for name in IntervalBuffer.FIELDS:
        np.testing.assert_array_equal(getattr(loaded, name), getattr(buffer, name), err_msg=name)


def test_a_partly_filled_buffer_writes_only_its_filled_rows(tmp_path):
    buffer = filled(10, 2)
    path = tmp_path / "replay.npz"
    buffer.save(path)
    with np.load(path) as data:
        assert data["observation"].shape == (2, SLOTS, OBSERVATION_SIZE) and int(data["tag"]) == 0
    loaded = IntervalBuffer(10, SLOTS)
    assert loaded.load(path) == 0
    assert (loaded.size, loaded.position) == (2, 2)
    assert_row(loaded, 0, 0)
    assert_row(loaded, 1, 1)
    IntervalBuffer(10, SLOTS).save(tmp_path / "empty.npz", tag=5)  # an empty buffer too
    empty = IntervalBuffer(10, SLOTS)
    assert empty.load(tmp_path / "empty.npz") == 5 and (empty.size, empty.position) == (0, 0)


def test_a_buffer_of_another_size_is_refused(tmp_path):
    path = tmp_path / "replay.npz"
    filled(4, 3).save(path)
    with pytest.raises(ValueError, match="a buffer of another size"):
        IntervalBuffer(4, SLOTS + 1).load(path)  # other slots
    with pytest.raises(ValueError, match="a buffer of another size"):
        IntervalBuffer(2, SLOTS).load(path)  # 3 intervals do not fit in 2


def test_save_replaces_the_file_atomically(tmp_path):
    """A reader of the old file still reads it whole while a new one is written: the new file is written
    beside it and renamed over it, never into it; nothing is left behind, not even when the rename fails."""
    path = tmp_path / "replay.npz"
    filled(4, 2).save(path, tag=1)
    with path.open("rb") as old:
        filled(4, 3).save(path, tag=2)
        with np.load(old) as data:
            assert int(data["tag"]) == 1 and int(data["size"]) == 2
    with np.load(path) as data:
        assert int(data["tag"]) == 2 and int(data["size"]) == 3
    assert sorted(p.name for p in tmp_path.iterdir()) == ["replay.npz"]
    folder = tmp_path / "taken"
    (folder / "inside").mkdir(parents=True)  # a folder where the file should go: the rename fails
    with pytest.raises(OSError):
        filled(4, 2).save(folder, tag=3)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["replay.npz", "taken"]
    assert [p.name for p in folder.iterdir()] == ["inside"]
