"""The Python module `norm`, as a robot program uses it.

Run by ctest (python/pytest) with PYTHONPATH at the built module, NORM_ROOT at
the source tree and NORM_BINARY at the `norm` command.
"""
import os
import re
import subprocess
import threading
import time

import pytest

import norm

ROOT = os.environ.get("NORM_ROOT", os.path.join(os.path.dirname(__file__), "..", ".."))
THESIS = os.path.join(ROOT, "norms", "social-speed.norm")
COMPLETE = os.path.join(ROOT, "norms", "social-speed-complete.norm")


def frame(distance, topology="open", density="sparse", interaction="following", time=None):
    f = {"environment": {"topology": topology, "density": density},
         "agent": [{"id": 1, "target": True, "interaction": interaction, "distance": distance}]}
    if time is not None:
        f["time"] = time
    return f


@pytest.fixture(scope="module")
def thesis():
    return norm.compile(THESIS)


def test_network_names_its_operators_and_outputs(thesis):
    assert thesis.operators[:2] == ["pursuit", "follow"]
    assert len(thesis.operators) == 9
    assert thesis.outputs == ["max-speed", "follow-distance", "waypoint"]


def test_decisions_follow_table_one(thesis):
    agent = norm.Agent(thesis)
    agent.set_frame(frame(6.0))
    d = agent.step()
    assert (d.selected, d.outcome, d.impasse) == ("pursuit", "selected", False)
    assert d.candidates == ["pursuit"]
    assert d.outputs == {"max-speed": 1.0, "follow-distance": 1.2, "waypoint": "behind"}
    assert d.bindings["a"] == agent.step().bindings["a"]  # the same person, an object id
    agent.set_frame(frame(2.0))
    d = agent.step()
    assert d.selected == "follow" and d.outputs["max-speed"] == pytest.approx(0.4)
    # Table II: a crowd outranks pursuit.
    agent.set_frame(frame(6.0, density="crowded"))
    d = agent.step()
    assert d.selected == "crowded-environment"
    assert sorted(d.candidates) == ["crowded-environment", "pursuit"]
    assert d.cycle == 4


def test_an_impasse_is_reported(thesis):
    # Exactly 4 m: neither pursuit (> 4) nor follow (< 4) is proposed.
    agent = norm.Agent(thesis)
    agent.set_frame(frame(4.0))
    d = agent.step()
    assert d.selected is None and d.impasse and d.outcome == "none"
    # Soar 9.6: arrived ties with a topology operator.
    agent.set_frame(frame(2.0, interaction="arrived"))
    d = agent.step()
    assert d.outcome == "tie" and sorted(d.involved) == ["arrived", "follow"]


def test_typed_set_on_objects(thesis):
    agent = norm.Agent(thesis)
    env = agent.add("environment", topology="corridor", density="sparse")
    person = agent.add("agent", {"id": 1, "target": True, "interaction": "following"}, distance=5)
    assert agent.step().selected == "corridor-pursuit"  # an int for a length: 5 m
    agent.set(person, distance=1.5)
    assert agent.step().selected == "corridor-follow"
    agent.set(env, topology="nearing-intersection")
    assert agent.step().selected == "intersection"
    agent.unset(person, "distance")
    agent.set(env, topology="open")
    d = agent.step()
    assert d.selected is None and d.outcome == "none"
    agent.set(person, distance=None)  # None unsets too
    agent.remove(person)
    with pytest.raises(norm.PerceptionError, match="no object"):
        agent.set(person, distance=1.0)


def test_perception_errors_say_what_is_wrong(thesis):
    agent = norm.Agent(thesis)
    env = agent.add("environment")
    with pytest.raises(norm.PerceptionError, match=r"`opne` is not a value"):
        agent.set(env, topology="opne")
    with pytest.raises(norm.PerceptionError, match=r"has no attribute \^colour"):
        agent.set(env, colour="red")
    with pytest.raises(norm.PerceptionError, match=r"unknown input `robot`"):
        agent.add("robot")
    person = agent.add("agent")
    with pytest.raises(norm.PerceptionError, match=r"\^distance wants a number, not a bool"):
        agent.set(person, distance=True)
    with pytest.raises(norm.PerceptionError, match=r"finite"):
        agent.set(person, distance=float("nan"))
    with pytest.raises(norm.PerceptionError, match=r"has no attribute \^height"):
        agent.set_frame({"agent": [{"height": 1.8}]})
    with pytest.raises(norm.PerceptionError, match=r"unknown operator `persuit`"):
        agent.why("persuit")
    assert issubclass(norm.PerceptionError, norm.Error)
    assert issubclass(norm.CompileError, norm.Error)


def test_compile_errors_carry_the_diagnostics(tmp_path):
    with pytest.raises(norm.CompileError) as e:
        norm.compile_source("import std.perception\noperator x (state ^foo 1) --> slowed\n", name="bad.norm")
    text = str(e.value)
    assert re.search(r"bad\.norm:2:\d+: error: the state has no attribute \^foo", text)
    with pytest.raises(norm.CompileError, match="missing.norm"):
        norm.compile(str(tmp_path / "missing.norm"))
    with pytest.raises(norm.CompileError):
        norm.load_bytes(b"not a network")


def test_why_and_why_not(thesis):
    agent = norm.Agent(thesis)
    agent.set_frame(frame(6.0))
    agent.step()
    assert "the first condition that fails" in agent.why_not("follow")
    assert "(<a> ^distance < 4 m)" in agent.why("follow")
    assert "matches" in agent.why("pursuit") and "fails" not in agent.why("pursuit")
    assert "pursuit" in agent.preference_chain()
    assert "^distance 6" in agent.working_memory()


def test_a_normc_loads_and_decides_the_same(tmp_path, thesis):
    binary = os.environ.get("NORM_BINARY")
    if not binary:
        pytest.skip("NORM_BINARY is not set")
    out = tmp_path / "thesis.normc"
    subprocess.run([binary, "build", THESIS, "-o", str(out)], check=True)
    for net in (norm.load(str(out)), norm.load_bytes(out.read_bytes())):
        a, b = norm.Agent(net), norm.Agent(thesis)
        for d in (1.0, 3.9, 4.0, 4.1, 8.0):
            for topology in ("open", "corridor", "on-intersection"):
                a.set_frame(frame(d, topology))
                b.set_frame(frame(d, topology))
                da, db = a.step(), b.step()
                assert (da.selected, da.outcome, da.outputs) == (db.selected, db.outcome, db.outputs)


def test_norm_tests_run_from_python(tmp_path):
    results = norm.test(THESIS)
    assert len(results) >= 10 and all(r.passed for r in results)
    src = tmp_path / "wrong.norm"
    src.write_text(open(THESIS).read() + '''
test "a wrong expectation" {
  given (environment ^topology open ^density sparse)
        (agent ^id 1 ^target true ^interaction following ^distance 6 m)
  expect follow
}
''')
    failed = [r for r in norm.test(str(src)) if not r.passed]
    assert [r.name for r in failed] == ["a wrong expectation"]
    assert re.search(r"wrong\.norm:\d+:\d+: .*follow", failed[0].failure)
    with pytest.raises(norm.CompileError):
        norm.test(str(tmp_path / "none.norm"))


def test_compile_releases_the_gil():
    # A large generated base takes tens of milliseconds to compile; a Python
    # thread that counts meanwhile must get on with it (the GIL is released).
    ops = "\n".join(
        f'operator op{i} "o" (state ^agent <a>) (<a> ^target true ^distance > {i % 50}.{i % 7} m) --> slowed'
        for i in range(400))
    text = ("import std.perception\nimport std.proxemics\n"
            'behavior slowed "s" { ^max-speed comfortable-speed ^follow-distance personal-distance '
            "^waypoint behind }\n" + ops)
    count = [0]
    stop = threading.Event()

    def counter():
        while not stop.is_set():
            count[0] += 1

    t = threading.Thread(target=counter)
    t.start()
    time.sleep(0.05)
    t0, c0 = time.perf_counter(), count[0]
    net = norm.compile_source(text, "big.norm")
    during, elapsed = count[0] - c0, time.perf_counter() - t0
    time.sleep(0.05)
    t1, c1 = time.perf_counter(), count[0]
    time.sleep(elapsed)
    rate = (count[0] - c1) / (time.perf_counter() - t1)
    stop.set()
    t.join()
    assert len(net.operators) == 400
    assert elapsed > 0.01, "the base compiles too fast to tell"
    # Held, the counter gets a few percent (what runs before the call takes the GIL);
    # released, most of its rate. 10 % keeps clear of both on a loaded machine.
    assert during > 0.1 * rate * elapsed, (during, rate * elapsed)


def test_agents_step_in_threads_as_they_do_alone(thesis):
    frames = [frame(0.5 + 0.37 * (i % 23), ("open", "corridor")[i % 2], ("sparse", "crowded")[i % 5 == 0])
              for i in range(400)]

    def run(agent, out):
        for f in frames:
            agent.set_frame(f)
            d = agent.step()
            out.append((d.selected, d.outcome, d.outputs["max-speed"]))

    alone = []
    run(norm.Agent(thesis), alone)
    outs = [[] for _ in range(4)]
    threads = [threading.Thread(target=run, args=(norm.Agent(thesis), o)) for o in outs]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(o == alone for o in outs)


def test_parallel_compiles_give_the_same_networks(tmp_path):
    nets = [None] * 6

    def build(i):
        nets[i] = norm.compile(COMPLETE if i % 2 else THESIS)

    threads = [threading.Thread(target=build, args=(i,)) for i in range(6)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert [len(n.operators) for n in nets] == [9, len(norm.compile(COMPLETE).operators)] * 3


def test_closed_loop_from_python_frames():
    """A robot follows a person along a 60 m route: open area, then a corridor,
    a crowd between 20 and 30 m. Python makes the frames and moves the robot at
    the speed the norms allow; the norms decide every 50 ms."""
    net = norm.compile(COMPLETE)
    agent = norm.Agent(net)
    dt, person, robot, t = 0.05, 3.0, 0.0, 0.0
    log = []
    while robot < 57.0 and t < 200.0:
        gap = person - robot
        topology = "open" if robot < 35.0 else "corridor"
        density = "crowded" if 20.0 <= robot < 30.0 else "sparse"
        agent.set_frame(frame(gap, topology, density, time=t))
        d = agent.step()
        limit, keep = d.outputs["max-speed"], d.outputs["follow-distance"]
        speed = min(limit, max(0.0, (gap - keep) / dt))  # never closer than the follow distance
        robot += speed * dt
        person = min(60.0, person + 0.8 * dt)  # the person walks at 0.8 m/s to the end, and waits
        t += dt
        log.append((t, gap, d.selected, limit, speed))
    chosen = {s for (_, _, s, _, _) in log}
    assert {"pursuit", "follow", "corridor-pursuit", "crowded-environment"} <= chosen
    assert all(speed <= limit + 1e-12 for (_, _, _, limit, speed) in log)
    # In the crowd the robot is slow even when the gap grows past 4 m.
    crowd = [(g, limit) for (_, g, s, limit, _) in log if s == "crowded-environment"]
    assert crowd and all(limit == pytest.approx(0.4) for (_, limit) in crowd)
    assert max(g for (g, _) in crowd) > 4.0
    # Pursuit closes the gap: after the crowd the robot catches up and arrives.
    assert t < 200.0, "the robot never reached the person"
    after = [g for (_, g, s, _, _) in log if s == "corridor-pursuit"]
    assert after and after[-1] < after[0]
    assert min(g for (_, g, _, _, _) in log) >= 1.2 - 1e-9  # the follow distance is kept


def test_the_readme_example_runs_and_prints_what_the_readme_says(capsys, monkeypatch):
    readme = open(os.path.join(ROOT, "README.md")).read()
    block = re.search(r"```python\n(.*?)```", readme, re.S).group(1)
    assert len([line for line in block.splitlines() if line.strip()]) <= 10
    monkeypatch.chdir(ROOT)
    exec(compile(block, "README.md", "exec"), {})
    out = capsys.readouterr().out.splitlines()
    assert out[0] == "pursuit 1.0 ['pursuit']"
    assert out[1].startswith("crowded-environment 0.4 ")
    assert out[2] == "follow 0.4 ['follow']"
    assert "`pursuit` does not match" in out[3]
    assert "<- the first condition that fails" in "\n".join(out)
