"""Every shipped scenario generates valid episodes; bad files fail with a message naming file and field."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lognav.scenarios.schema import ScenarioError, available_scenarios, load_scenario
from lognav.sim import ROBOT_RADIUS, World

SHIPPED = available_scenarios()
EXPECTED = {
    "crowd",
    "crowd_walls",
    "crowd_walls12",
    "circle",
    "narrow",
    "env_a_crowd",
    "env_a_narrow",
    "circle1",
    "circle2",
    "cross",
    "corridor",
    "real_static",
    "real_fast",
    "real_blocked",
    "real_pedestrians",
    "real_corridor",
    "real_corridor_person",
}
PAPER_COUNTS = {  # (robots, obstacles) fixed by the paper
    "env_a_crowd": (6, 16),
    "env_a_narrow": (6, 3),
    "circle1": (15, 8),
    "circle2": (20, 16),
    "cross": (8, 0),
    "corridor": (6, 0),
}


def test_all_paper_scenarios_are_shipped():
    assert EXPECTED <= set(SHIPPED)


@pytest.mark.parametrize("name", sorted(PAPER_COUNTS))
def test_paper_counts(name):
    sc = load_scenario(name)
    assert (sc.n_robots, sc.n_obstacles) == PAPER_COUNTS[name]


def test_circle_radius_ranges_and_antipodal_goals():
    for name, (lo, hi) in {"circle1": (5, 7), "circle2": (4, 6)}.items():
        w = World.from_scenario(name, seed=0)
        r = np.hypot(*w.poses[:, :2].T)
        assert np.all((r >= lo) & (r <= hi))
        np.testing.assert_allclose(w.goals, -w.poses[:, :2], atol=1e-12)


@pytest.mark.parametrize("name", SHIPPED)
def test_twenty_seeds_give_valid_episodes(name):
    w = World.from_scenario(name, seed=0)
    sc = w.scenario
    for seed in range(20):
        w.reset(seed)
        starts, goals = w.poses[:, :2], w.goals
        assert starts.shape == (sc.n_robots, 2) and w.scans.shape == (sc.n_robots, 960)
        assert len(w.circles) + len(w.polygons) == sc.n_obstacles
        # starts and goals clear of obstacles, walls and each other
        assert np.all(w.layout.clearance(starts) >= ROBOT_RADIUS), (name, seed)
        assert np.all(w.layout.clearance(goals) >= ROBOT_RADIUS), (name, seed)
        if sc.n_robots > 1:
            d = np.hypot(*(starts[:, None] - starts[None]).transpose(2, 0, 1))
            g = np.hypot(*(goals[:, None] - goals[None]).transpose(2, 0, 1))
            off = ~np.eye(sc.n_robots, dtype=bool)
            assert d[off].min() > 2 * ROBOT_RADIUS and g[off].min() > 2 * ROBOT_RADIUS
        # nothing collides at the start: one step standing still changes no flag
        w.step(np.zeros((w.n, 2)))
        if not sc.pedestrians:
            assert not w.collided.any() and not w.arrived.any()
        assert np.all((w.scans >= 0) & (w.scans <= 6.0))


def test_same_seed_same_episode_bit_for_bit():
    a = World.from_scenario("circle2", seed=7)
    b = World.from_scenario("circle2", seed=7)
    rng = np.random.default_rng(0)
    for _ in range(60):
        act = rng.uniform([0, -1], [0.6, 1], (a.n, 2))
        a.step(act)
        b.step(act)
    assert a.poses.tobytes() == b.poses.tobytes() and a.scans.tobytes() == b.scans.tobytes()
    assert a.collided.tolist() == b.collided.tolist()
    c = World.from_scenario("circle2", seed=8)
    assert c.poses.tobytes() != World.from_scenario("circle2", seed=7).poses.tobytes()


def test_reset_with_seed_reproduces_and_without_seed_continues():
    w = World.from_scenario("crowd", seed=3)
    first = w.poses.copy()
    w.reset()
    assert not np.array_equal(first, w.poses)
    w.reset(3)
    assert np.array_equal(first, w.poses)


def test_noise_and_dropout_are_seeded_and_calibrated(tmp_path):
    import yaml

    d = load_scenario("circle2").model_dump(mode="json")
    d["lidar"] = {"noise_std": 0.05, "dropout": 0.1}
    p = tmp_path / "noisy.yaml"
    p.write_text(yaml.safe_dump(d))
    a, b = World.from_scenario(p, seed=1), World.from_scenario(p, seed=1)
    clean = World.from_scenario("circle2", seed=1)
    assert a.scans.tobytes() == b.scans.tobytes()
    hit = clean.scans < 6.0
    dropped = hit & (a.scans == 6.0)
    assert abs(dropped.sum() / hit.sum() - 0.1) < 0.02
    err = (a.scans - clean.scans)[hit & ~dropped]
    assert abs(err.std() - 0.05) < 0.005 and abs(err.mean()) < 0.005
    assert np.all(a.scans[~hit] == 6.0)  # misses stay misses


def test_user_yaml_path_is_accepted(tmp_path):
    p = tmp_path / "mine.yaml"
    p.write_text(
        "time_limit: 10\nbounds: [-3, -3, 3, 3]\nboundary_walls: true\n"
        "obstacles:\n  - {shape: circle, center: [0, 0], radius: 0.5}\n"
        "robots: {placement: random, count: 3, start_region: [-2.5, -2.5, 2.5, 2.5],"
        " goal_region: [-2.5, -2.5, 2.5, 2.5]}\n"
    )
    w = World.from_scenario(str(p), seed=0)
    assert w.name == "mine" and w.n == 3 and w.max_steps == 100 and w.walls.shape == (4, 4)


BAD = {
    "not yaml": ("time_limit: [1, 2\n", "invalid YAML"),
    "top level list": ("- 1\n- 2\n", "expected a mapping"),
    "missing robots": ("time_limit: 10\nbounds: [0, 0, 5, 5]\n", "field 'robots': Field required"),
    "negative time": (
        "time_limit: -1\nbounds: [0, 0, 5, 5]\nrobots: {placement: fixed, starts: [[1,1,0]], "
        "goals: [[2,2]]}\n",
        "field 'time_limit'",
    ),
    "typo field": (
        "time_limit: 10\nbounds: [0, 0, 5, 5]\nrobotz: 3\nrobots: {placement: fixed, "
        "starts: [[1,1,0]], goals: [[2,2]]}\n",
        "field 'robotz': Extra inputs are not permitted",
    ),
    "inverted bounds": (
        "time_limit: 10\nbounds: [5, 0, 0, 5]\nrobots: {placement: fixed, starts: [[1,1,0]], "
        "goals: [[2,2]]}\n",
        "field 'bounds': rectangle",
    ),
    "circle without radius": (
        "time_limit: 10\nbounds: [0, 0, 5, 5]\nrobots: {placement: circle, count: 4}\n",
        "placement 'circle' needs field 'radius'",
    ),
    "concave polygon": (
        "time_limit: 10\nbounds: [0, 0, 5, 5]\nobstacles:\n  - {shape: polygon, vertices: "
        "[[0,0],[2,0],[1,0.2],[1,2]]}\nrobots: {placement: fixed, starts: [[4,4,0]], goals: [[3,3]]}\n",
        "field 'obstacles[0].vertices': polygon vertices must form a convex polygon",
    ),
    "unknown shape": (
        "time_limit: 10\nbounds: [0, 0, 5, 5]\nobstacles:\n  - {shape: star, center: [1, 1]}\n"
        "robots: {placement: fixed, starts: [[4,4,0]], goals: [[3,3]]}\n",
        "field 'obstacles[0]'",
    ),
    "starts goals mismatch": (
        "time_limit: 10\nbounds: [0, 0, 5, 5]\nrobots: {placement: fixed, "
        "starts: [[1,1,0], [2,2,0]], goals: [[3,3]]}\n",
        "2 starts but 1 goals",
    ),
    "size range inverted": (
        "time_limit: 10\nbounds: [0, 0, 5, 5]\nrandom_obstacles:\n  - {count: 2, size: [0.5, "
        "0.2], region: [0, 0, 5, 5]}\nrobots: {placement: fixed, starts: [[1,1,0]], "
        "goals: [[3,3]]}\n",
        "field 'random_obstacles[0].size': range",
    ),
    "aspect above one": (
        "time_limit: 10\nbounds: [0, 0, 5, 5]\nrandom_obstacles:\n  - {count: 2, size: [0.2, "
        "0.5], aspect: [0.5, 2.0], region: [0, 0, 5, 5]}\nrobots: {placement: fixed, starts: "
        "[[1,1,0]], goals: [[3,3]]}\n",
        "field 'random_obstacles[0].aspect': aspect (short/long side ratio) must lie in (0, 1]",
    ),
}


def _rectangle_sides(polygons) -> np.ndarray:
    """`(R, 2)` (short, long) side lengths (m) of the 4-vertex polygons (the rectangles), in order."""
    sides = [
        sorted((np.linalg.norm(v[1] - v[0]), np.linalg.norm(v[2] - v[1]))) for v in polygons if len(v) == 4
    ]
    return np.array(sides).reshape(-1, 2)


def _side_ratios(polygons) -> np.ndarray:
    """Short/long side ratio of each rectangle."""
    sides = _rectangle_sides(polygons)
    return sides[:, 0] / sides[:, 1]


def _half_diagonals(polygons) -> np.ndarray:
    """Half-diagonal (m) of each polygon, vertex 0 to vertex 2 (a rectangle's circumradius)."""
    return np.array([np.linalg.norm(v[2] - v[0]) / 2 for v in polygons])


def _rectangles_yaml(count: int, size, aspect, half_width: float, region: float, clearance: float) -> str:
    """A scenario of `count` random rectangles only (`aspect` None: the default), drawn `clearance` m apart
    in the square of half-width `region` of a `half_width` room (m)."""
    a = "" if aspect is None else f"aspect: [{aspect[0]}, {aspect[1]}], "
    h, r = half_width, region
    return (
        f"time_limit: 10\nbounds: [{-h}, {-h}, {h}, {h}]\nrandom_obstacles:\n  - {{count: {count}, shapes: "
        f"{{circle: 0, rectangle: 1, polygon: 0}}, size: [{size[0]}, {size[1]}], {a}region: [{-r}, {-r}, {r}, "
        f"{r}], clearance: {clearance}}}\nrobots: {{placement: fixed, starts: "
        f"[[{h - 0.2},{h - 0.2},0]], goals: [[{h - 0.2},{0.2 - h}]]}}\n"
    )


def test_random_rectangles_honour_the_aspect_range(tmp_path):
    """Wall pieces: `aspect: [0.08, 0.12]` gives rectangles whose short/long side ratio lies in that range
    and whose half-diagonal lies in `size`; without it the ratio stays in the default [tan 22.5 deg, 1]."""
    p, q = tmp_path / "walls.yaml", tmp_path / "default.yaml"
    p.write_text(_rectangles_yaml(6, (1.0, 1.4), (0.08, 0.12), 6, 5, 0.2))
    q.write_text(_rectangles_yaml(6, (1.0, 1.4), None, 6, 5, 0.2))
    for seed in range(5):
        polys = World.from_scenario(p, seed=seed).polygons
        r = _side_ratios(polys)
        assert len(r) == 6 and np.all((r > 0.08 - 1e-6) & (r < 0.12 + 1e-6)), r
        half_diag = _half_diagonals(polys)
        assert np.all((half_diag > 1.0 - 1e-6) & (half_diag < 1.4 + 1e-6))
        r = _side_ratios(World.from_scenario(q, seed=seed).polygons)
        assert len(r) == 6 and np.all(r > np.tan(np.pi / 8) - 1e-6), r


@settings(derandomize=True, max_examples=40, deadline=None)
@given(
    lo=st.floats(0.02, 1.0),
    width=st.floats(0.0, 1.0),
    size_lo=st.floats(0.2, 1.2),
    seed=st.integers(0, 2**31 - 1),
)
def test_any_aspect_range_bounds_every_rectangle(tmp_path_factory, lo, width, size_lo, seed):
    """Property: for any aspect range [lo, hi] in (0, 1] and size range, every random rectangle has its side
    ratio in [lo, hi] and its half-diagonal in the size range."""
    hi = min(1.0, lo + width)
    p = tmp_path_factory.mktemp("aspect") / "a.yaml"
    p.write_text(_rectangles_yaml(3, (size_lo, size_lo + 0.3), (lo, hi), 8, 6, 0.1))
    polys = World.from_scenario(p, seed=seed).polygons
    r = _side_ratios(polys)
    assert len(r) == 3 and np.all((r >= lo - 1e-6) & (r <= hi + 1e-6)), (r, lo, hi)
    half_diag = _half_diagonals(polys)
    assert np.all((half_diag >= size_lo - 1e-6) & (half_diag <= size_lo + 0.3 + 1e-6)), half_diag


def test_crowd_walls_is_the_crowd_plus_three_wall_pieces():
    """The training crowd of both combinations (session 6): every episode has the crowd's 16 obstacles and
    3 rectangles 1.6-3 m long and at most 0.15 as thick as long, all inside the walled room."""
    for seed in range(5):
        w = World.from_scenario("crowd_walls", seed=seed)
        walls = w.polygons[:3]  # the wall pieces are drawn first
        assert w.scenario.n_obstacles == 19 and all(len(v) == 4 for v in walls)
        assert np.all(_side_ratios(walls) <= 0.15 + 1e-6)
        longest = sorted(_rectangle_sides(walls)[:, 1])[-3:]
        assert 1.6 * np.cos(np.arctan(0.15)) - 1e-6 <= longest[0] and longest[-1] <= 3.0 + 1e-6, longest
        assert all(np.all(np.abs(v) < 4.5) for v in w.polygons)


def test_crowd_walls12_is_crowd_walls_with_twelve_robots():
    """Comb1's crowd from session 23 on: `crowd_walls` but for 12 robots instead of 8. Obstacles are drawn
    before robots, so a seed draws the very same room, wall pieces and obstacles in both."""
    a, b = load_scenario("crowd_walls"), load_scenario("crowd_walls12")
    assert a.model_dump(exclude={"name", "description", "robots"}) == b.model_dump(
        exclude={"name", "description", "robots"}
    )
    assert a.robots.model_dump(exclude={"count"}) == b.robots.model_dump(exclude={"count"})
    assert (a.robots.count, b.robots.count) == (8, 12)
    for seed in range(3):
        w8, w12 = (
            World.from_scenario("crowd_walls", seed=seed),
            World.from_scenario("crowd_walls12", seed=seed),
        )
        g8, g12 = w8.geometry(), w12.geometry()
        assert np.array_equal(g8.circles, g12.circles) and np.array_equal(g8.segments, g12.segments)
        assert w12.n == 12 and w12.scenario.n_obstacles == 19
        d = np.linalg.norm(w12.poses[:, None, :2] - w12.poses[None, :, :2], axis=-1) + np.eye(12) * 9
        assert d.min() >= b.robots.min_separation - 1e-9


def test_crowd_doors_doors_stay_open_and_most_robots_cross():
    """The session-14 trial crowd: a wall at x = 0 with two 1.2 m doors; obstacles keep 0.7 m off every wall,
    so both doors are always passable, and random starts and goals put about 60 % of the robots across."""
    crossing = []
    for seed in range(20):
        w = World.from_scenario("crowd_doors", seed=seed)
        assert w.scenario.n_obstacles == 12
        door_centres = np.array([[0.0, -2.0], [0.0, 2.0]])
        # a robot-sized disc fits in each door with room to spare (the door jambs are 0.6 m away)
        assert np.all(w.layout.clearance(door_centres) >= 0.6 - 1e-9)
        crossing.append(np.sign(w.poses[:, 0]) != np.sign(w.goals[:, 0]))
    assert 0.5 <= np.mean(crossing) <= 0.75, np.mean(crossing)  # 0.63 over 200 seeds


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_files_are_rejected_with_file_field_and_reason(tmp_path, case):
    text, expected = BAD[case]
    p = tmp_path / "bad.yaml"
    p.write_text(text)
    with pytest.raises(ScenarioError) as e:
        World.from_scenario(p)
    assert str(p) in str(e.value) and expected in str(e.value), str(e.value)


def test_unplaceable_scenarios_fail_clearly(tmp_path):
    p = tmp_path / "jammed.yaml"
    p.write_text(
        "time_limit: 10\nbounds: [0, 0, 2, 2]\nrandom_obstacles:\n  - {count: 30, size: [0.4, 0.5], "
        "region: [0, 0, 2, 2]}\nrobots: {placement: fixed, starts: [[1,1,0]], goals: [[1.5,1.5]]}\n"
    )
    with pytest.raises(ScenarioError, match="random_obstacles\\[0\\].*could not place 30 obstacles"):
        World.from_scenario(p)
    q = tmp_path / "crowded.yaml"
    q.write_text(
        "time_limit: 10\nbounds: [0, 0, 1, 1]\nrobots: {placement: random, count: 10, "
        "start_region: [0, 0, 1, 1], goal_region: [0, 0, 1, 1]}\n"
    )
    with pytest.raises(ScenarioError, match="field 'robots': could not place robot"):
        World.from_scenario(q)


def test_unknown_scenario_name_lists_the_shipped_ones():
    with pytest.raises(ScenarioError, match="unknown scenario 'nope'.*circle2"):
        load_scenario("nope")
