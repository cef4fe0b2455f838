"""Benchmark: the console's foil answers over HTTP on loopback (target: p95 <= 100 ms on 4x7).

A real ``cemrs serve sar-1`` runs in its own process on a free loopback port, as an
operator starts it; every number is the wall-clock time from sending ``POST /foils`` to
having the answer's JSON, as the page sees it. (Run in this process, the client and the
server would share one interpreter lock and each answer would wait for the other.)

1. One operator: a session on each built-in 4x7 scenario (S planned first, not timed),
   then foils of every kind (put on, take off, swap, order) one after another, each asked
   twice; first answers and repeats are both reported.
2. The load: 20 sessions at once on 3 scenarios, 10 foils each, 200 foils in all, every
   answer checked; the p95 under that load is reported (it queues behind the planner, which
   answers one question at a time).

    .venv/bin/python benchmarks/bench_console.py [--sessions 20] [--foils 10]
"""

from __future__ import annotations

import argparse
import os
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import httpx

from cemrs_core.scenarios.loader import builtin_names, load_scenario

TARGET_MS = 100.0


def foils_for(state: dict[str, Any], limit: int) -> list[list[str]]:
    """Questions S allows, of every kind in turn: put on, take off, swap, order."""
    alloc = state["plan"]["solution"]["allocation"]
    robots = [r["name"] for r in state["domain"]["robots"]]
    kinds: list[list[list[str]]] = [[], [], [], []]
    for task, team in alloc.items():
        kinds[0] += [[f"{r} -> {task}"] for r in robots if r not in team]
        if team:
            kinds[1].append([f"{team[0]} -/-> {task}"])
            kinds[2] += [[f"{task}: {team[0]} => {r}"] for r in robots if r not in team][:1]
    tasks = list(alloc)
    kinds[3] = [[f"{a} < {b}"] for a, b in zip(tasks, tasks[1:], strict=False)]
    out: list[list[str]] = []
    while len(out) < limit and any(kinds):
        for k in kinds:
            if k and len(out) < limit:
                out.append(k.pop(0))
    return out


def ask(c: httpx.Client, sid: str, foil: list[str]) -> tuple[float, int, dict[str, Any]]:
    start = time.perf_counter()
    r = c.post(f"/api/sessions/{sid}/foils", json={"foil": foil})
    body = r.json()
    return (time.perf_counter() - start) * 1000, r.status_code, body


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def serve(folder: Path) -> tuple[subprocess.Popen[str], str]:
    """``cemrs serve sar-1`` on a free port; returns once it says the console is up."""
    port = free_port()
    cemrs = str(Path(sys.executable).with_name("cemrs"))
    proc = subprocess.Popen([cemrs, "serve", "sar-1", "--port", str(port), "--db", str(folder / "bench.db")],
                            stderr=subprocess.PIPE, stdout=subprocess.DEVNULL, text=True, cwd=folder,
                            env={**os.environ, "PYTHONUNBUFFERED": "1"})
    assert proc.stderr is not None
    for line in proc.stderr:
        if "console at" in line:
            return proc, f"http://127.0.0.1:{port}"
    raise SystemExit(f"cemrs serve did not start (exit {proc.wait()})")


def pct(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(q * (len(ordered) - 1))))]


def one_operator(url: str) -> tuple[list[float], list[float], list[float], int]:
    firsts: list[float] = []
    repeats: list[float] = []
    explains: list[float] = []  # the explainer's own share (stats.explain_seconds)
    errors = 0
    print(f"{'scenario':<8} {'foil':<34} {'first ms':>9} {'again ms':>9} {'explain ms':>11}")
    with httpx.Client(base_url=url, timeout=600) as c:
        for name in builtin_names():
            d = load_scenario(name)
            if len(d.robots) != 4 or len(d.tasks) != 7:
                continue
            state = c.post("/api/sessions", json={"scenario": name, "label": "bench"}).json()
            for foil in foils_for(state, 8):
                first, s1, _ = ask(c, state["id"], foil)
                again, s2, body = ask(c, state["id"], foil)
                errors += (s1 != 200) + (s2 != 200)
                firsts.append(first)
                repeats.append(again)
                explains.append(body.get("stats", {}).get("explain_seconds", 0.0) * 1000)
                print(f"{name:<8} {'; '.join(foil):<34} {first:9.1f} {again:9.1f} {explains[-1]:11.1f}")
    return firsts, repeats, explains, errors


def load(url: str, sessions: int, foils: int) -> tuple[list[float], int, float]:
    def operator(n: int) -> list[tuple[float, int, bool]]:
        with httpx.Client(base_url=url, timeout=600) as c:
            state = c.post("/api/sessions", json={"scenario": f"sar-{1 + n % 3}", "label": f"load {n}"}).json()
            asks = foils_for(state, 40)
            out = []
            for i in range(foils):
                foil = asks[(n * 7 + i * 3) % len(asks)]
                ms, status, body = ask(c, state["id"], foil)
                right = status == 200 and bool(body.get("text")) and len(body.get("foil", [])) == len(foil)
                out.append((ms, status, right))
            return out

    start = time.perf_counter()
    with ThreadPoolExecutor(sessions) as pool:
        results = [r for batch in pool.map(operator, range(sessions)) for r in batch]
    wall = time.perf_counter() - start
    return [ms for ms, _, _ in results], sum(1 for _, _, right in results if not right), wall


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sessions", type=int, default=20)
    parser.add_argument("--foils", type=int, default=10)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        proc, url = serve(Path(tmp))
        try:
            firsts, repeats, explains, errors = one_operator(url)
            every = firsts + repeats
            p50, p95 = statistics.median(every), pct(every, 0.95)
            verdict = "meets" if p95 <= TARGET_MS else "MISSES"
            print(f"\none operator, {len(every)} answers: p50 {p50:.1f} ms, p95 {p95:.1f} ms, max {max(every):.1f} ms "
                  f"(first answers: p50 {statistics.median(firsts):.1f} ms, p95 {pct(firsts, 0.95):.1f} ms); "
                  f"{verdict} the {TARGET_MS:.0f} ms target")
            rest = [a - e for a, e in zip(repeats, explains, strict=True)]
            print(f"of which the explainer: p50 {statistics.median(explains):.1f} ms, "
                  f"p95 {pct(explains, 0.95):.1f} ms; the rest (HTTP, JSON, SQLite, the client): "
                  f"p50 {statistics.median(rest):.1f} ms")
            times, wrong, wall = load(url, args.sessions, args.foils)
            print(f"load: {args.sessions} sessions at once, {len(times)} foils in {wall:.1f} s "
                  f"({len(times) / wall:.1f} answers/s): p50 {statistics.median(times):.1f} ms, "
                  f"p95 {pct(times, 0.95):.1f} ms, max {max(times):.1f} ms; {wrong} wrong or failed")
        finally:
            proc.terminate()
            proc.wait(timeout=30)
    return 1 if errors or wrong else 0


if __name__ == "__main__":
    sys.exit(main())
