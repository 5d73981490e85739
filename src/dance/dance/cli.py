"""The ROS-free ``dance`` command line."""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from dance import DEFAULT_SONG
from dance.errors import CliError
from dance_nodes.parameters import DANCE_PLANNER, DYNAMIXEL_DRIVER, MUSIC_ANALYZER, ROBOT
from music_analyzer.corpus.split import HELD_OUT_PARTS

EXIT_OK, EXIT_ERROR, EXIT_USAGE = 0, 1, 2


def _progress(label: str) -> Callable[[float], None]:
    from tqdm import tqdm

    bar = tqdm(total=100, desc=label, unit="%", leave=False, disable=not sys.stderr.isatty(), bar_format="{l_bar}{bar}| {elapsed}")

    def update(fraction: float) -> None:
        bar.n = int(fraction * 100)
        bar.refresh()
        if fraction >= 1.0:
            bar.close()

    return update


def _say(message: str) -> None:
    """Progress for people at a terminal; scripts reading stderr get only errors."""
    if sys.stderr.isatty():
        print(message, file=sys.stderr)


def _analysis(args: argparse.Namespace) -> Any:
    from music_analyzer.analysis import MusicAnalysis, analyze

    if getattr(args, "analysis", None):
        return MusicAnalysis.from_json(args.analysis)
    return analyze(args.song, n_clusters=args.clusters, progress=lambda step: _say(f"analysis: {step}"))


def _library(args: argparse.Namespace) -> Any:
    from dance_description import load_robot
    from motion_library.library import MotionLibrary

    folders = args.clips or None
    return MotionLibrary(folders, load_robot(args.robot))


def _plan(args: argparse.Namespace, analysis: Any, library: Any) -> Any:
    from dance_planner.planner import parse_weights, plan_dance

    weights = parse_weights(args.weights) if args.weights else {}
    if args.motion_graph:
        from motion_library.motion_graph import with_compositions

        if args.motion_graph < 0:
            raise CliError(f"--motion-graph: expected a count of composed clips >= 0, got {args.motion_graph}")
        library = with_compositions(library.entries, library.robot, args.motion_graph, seed=args.seed)
        _say(f"motion graph: {len(library.graph.pieces)} pieces, {library.graph.edge_count} edges, {library.composed} composed clips")
    if getattr(args, "no_physics_check", False):
        return plan_dance(analysis, library, weights, solver=args.solver, baseline=args.baseline, seed=args.seed)
    from dance_planner.physics_check import plan_standing

    standing = plan_standing(analysis, library, weights, solver=args.solver, baseline=args.baseline, seed=args.seed)
    if standing.summary():
        _say(standing.summary())
    return standing.plan


def cmd_analyze(args: argparse.Namespace) -> int:
    analysis = _analysis(args)
    print(analysis.summary())
    if args.json:
        analysis.to_json(args.json)
        print(f"analysis JSON: {args.json}")
    if args.plot:
        from dance.plots import plot_analysis

        plot_analysis(analysis, Path(args.plot))
        print(f"plot: {args.plot}")
    return EXIT_OK


def cmd_clips(args: argparse.Namespace) -> int:
    from motion_library.features import predicted_alignment
    from motion_library.library import speed_profile_of

    library = _library(args)
    rows = []
    for entry in library.entries:
        clip, f = entry.clip, entry.features
        profile = entry.speed_profile if entry.speed_profile is not None else speed_profile_of(clip, library.kinematics)
        rows.append({"clip": entry.key, "beats": clip.beats, "tempo_bpm": clip.tempo_bpm, "tags": list(clip.tags),
                     "intensity": f.intensity, "span": f.span, "density": f.density,
                     "beat_agreement": entry.beat_agreement,
                     "predicted_alignment": predicted_alignment(profile, 60.0 / clip.tempo_bpm)})
    # beats on beat: motion beats (a hold counts where the motion arrives) on a declared beat; bas:
    # the planner's predicted alignment at the clip's own tempo (a hold's speed minimum is mid-hold)
    print(f"{'clip':28s} {'BPM':>5} {'I (m)':>7} {'S (m)':>7} {'D':>6} {'beats on beat':>13} {'bas':>5}")
    for r in rows:
        print(f"{r['clip']:28s} {r['tempo_bpm']:5.0f} {r['intensity']:7.2f} {r['span']:7.2f} {r['density']:6.3f} "
              f"{r['beat_agreement']:13.0%} {r['predicted_alignment']:5.2f}")
    print(f"{len(rows)} clips ({len({e.clip.name for e in library.entries})} files) from {', '.join(map(str, library.folders))}")
    checks = []
    if args.check:
        from motion_library.feasibility import check_clip
        from servo_driver.mujoco_backend import MujocoBackend

        sim = MujocoBackend(robot=library.robot)
        sim.connect()
        selected = [e for e in library.entries if not args.only or e.key in args.only]
        for n, entry in enumerate(selected):
            check = check_clip(entry, library.robot, sim)
            checks.append(check.to_dict())
            verdict = "ok  " if check.passed else "FAIL"
            print(f"[{n + 1}/{len(selected)}] {verdict} {check.clip:28s} tilt {check.max_tilt_deg:4.1f} deg, "
                  f"slide {check.max_foot_slide * 100:4.2f} cm, speed {check.peak_speed_ratio:4.0%} "
                  f"{'; '.join(check.problems)}")
        failed = [c["clip"] for c in checks if not c["passed"]]
        print(f"feasibility: {len(checks) - len(failed)}/{len(checks)} clips pass" + (f"; failing: {', '.join(failed)}" if failed else ""))
    if args.json:
        Path(args.json).write_text(json.dumps({"clips": rows, "checks": checks}, indent=1) + "\n")
    if args.plot:
        from motion_library.plots import plot_feature_spread

        plot_feature_spread(library, Path(args.plot))
        print(f"plot: {args.plot}")
    return EXIT_OK if all(c["passed"] for c in checks) else EXIT_ERROR


def cmd_import_bvh(args: argparse.Namespace) -> int:
    import numpy as np

    from dance_description import load_robot
    from motion_library.mocap.importer import DWELL, Importer

    if args.name and len(args.files) > 1:
        raise CliError("--name names the clips of one file; give one FILE or leave --name out")
    importer = Importer(load_robot(args.robot))
    reports = []
    for file in args.files:
        _, report = importer.run(file, Path(args.out), bpm=args.bpm, mapping=args.map, bars_per_clip=args.bars,
                                 name=args.name, progress=print,
                                 dwell=DWELL if args.dwell is None else args.dwell)
        reports.append(report.to_dict())
        kept = report.written
        print(f"{file}: {len(kept)} of {len(report.clips)} clips written to {args.out}, "
              f"{sum(c.bars[1] - c.bars[0] + 1 for c in kept)} of {report.bars} bars; "
              + (f"mean direction error {np.mean([c.direction_error_deg for c in kept]):.1f} deg "
                 f"({np.mean([c.first_direction_error_deg for c in kept]):.1f} deg before the physics retries, "
                 f"{np.mean([c.rest_direction_error_deg for c in kept]):.1f} deg standing still), predicted bas median "
                 f"{np.median([c.predicted_alignment for c in kept]):.2f}" if kept else "none passed"))
    if args.json:
        Path(args.json).write_text(json.dumps({"imports": reports}, indent=1) + "\n")
        print(f"report JSON: {args.json}")
    return EXIT_OK if all(r["clips_written"] for r in reports) else EXIT_ERROR


def cmd_plan(args: argparse.Namespace) -> int:
    analysis = _analysis(args)
    library = _library(args)
    plan = _plan(args, analysis, library)
    from dance_planner.planner import BASELINES

    if plan.solver in BASELINES and plan.solver != "lowest":
        quality = ""
    else:
        quality = " (proven optimal)" if plan.proven_optimal else f" (gap <= {plan.gap:.1%})"
    print(f"structure {analysis.labels}; {'baseline' if plan.solver in BASELINES else 'solver'} {plan.solver}; "
          f"E = {plan.score:.3f}{quality} in {plan.seconds:.2f} s")
    print("  " + ", ".join(f"{k} {v:.3f}" for k, v in plan.criteria.items()))
    for s in plan.segments:
        print(f"  {s.index:3d} {s.label} {s.start:7.2f}-{s.end:7.2f} s  {s.clip:26s} warp {s.warp:5.1%}")
    for note in plan.synthesis.notes:
        print(f"  note: {note}")
    if args.json:
        plan.to_json(args.json)
        print(f"plan JSON: {args.json}")
    if args.plot:
        from dance.plots import plot_plan

        plot_plan(analysis, plan, Path(args.plot))
        print(f"plot: {args.plot}")
    return EXIT_OK


def _backend(args: argparse.Namespace, library: Any, realtime: bool = False) -> Any:
    """MuJoCo (paced to the wall clock when ``realtime``), or with --port the Dynamixel servos
    (connected and set up)."""
    if not args.port:
        from servo_driver.mujoco_backend import MujocoBackend

        sim = MujocoBackend(robot=library.robot, realtime=realtime)
        sim.connect()
        return sim
    from servo_driver.dynamixel.backend import DynamixelBackend
    from servo_driver.dynamixel.config import load_bus_config

    backend = DynamixelBackend(library.robot, load_bus_config(args.config, port=args.port, baudrate=args.baudrate))
    backend.connect()
    backend.configure()
    for warning in backend.warnings:
        _say(f"warning: {warning}")
    return backend


def _latency_offset(args: argparse.Namespace) -> float:
    if args.latency_offset is not None:
        return float(args.latency_offset)
    from dance.calibration import read_latency_offset

    return read_latency_offset()


def _library_and_planner(args: argparse.Namespace) -> Any:
    import dance.perform  # noqa: F401  (the planner, the executor and MuJoCo: imported beside the analysis)

    return _library(args)


def _analysis_and_library(args: argparse.Namespace) -> tuple[Any, Any]:
    """Both at once, with the planner's imports: numba's code generation for librosa and numpy's
    work release the GIL, so on two cores the library's kinematics and imports mostly overlap."""
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(max_workers=1) as pool:
        library = pool.submit(_library_and_planner, args)
        analysis = _analysis(args)
        return analysis, library.result()


def _reference_beats(args: argparse.Namespace) -> Any:
    if not getattr(args, "reference_beats", None):
        return None
    from music_analyzer.reference import load_reference_beats

    return load_reference_beats(args.reference_beats).beats


def cmd_perform(args: argparse.Namespace) -> int:
    started = time.perf_counter()
    reference = _reference_beats(args)
    analysis, library = _analysis_and_library(args)
    from dance.perform import perform, write_report
    plan = _plan(args, analysis, library)
    backend = _backend(args, library)
    where = f"on the servos at {args.port}" if args.port else "in MuJoCo"
    seconds = min(analysis.duration, args.duration) if args.duration else analysis.duration
    _say(f"plan: {plan.solver}, E = {plan.score:.3f}; performing {seconds:.0f} s {where}")
    try:
        performance = perform(analysis, plan, library, backend, Path(args.video) if args.video else None,
                              _progress("dancing"), _latency_offset(args), args.duration, reference,
                              torque_off_at_rest=bool(args.port))
    finally:
        backend.close()
    report = performance.report
    offsets = {k: "n/a" if v is None else f"{v:.0f}" for k, v in report["beat_offset_ms"].items()}
    print(f"{Path(analysis.audio).name}: fell {report['fell']}, bas {report['bas']:.3f}, beat offset median "
          f"{offsets['median']} ms p95 {offsets['p95']} ms, "
          f"limit violations {report['limit_violations']}, peak speed {report['peak_speed_ratio']:.0%} of no-load, "
          f"tracking RMSE {report['tracking_rmse_rad']:.3f} rad ({time.perf_counter() - started:.1f} s)")
    truth = report["reference"]
    if truth is not None:
        median = "n/a" if truth["beat_offset_ms"]["median"] is None else f"{truth['beat_offset_ms']['median']:.0f}"
        print(f"against the reference beats ({truth['beats']}): bas {truth['bas']:.3f} (chance {truth['bas_chance']:.3f}), "
              f"beat offset median {median} ms, hit rate {truth['hit_rate']:.0%}; of the motion beats "
              f"({truth['density']:.2f} a beat) {truth['precision']:.0%} on a beat (chance {truth['precision_chance']:.0%})")
    for fault in report["faults"]:
        print(f"fault: {fault}", file=sys.stderr)
    if args.report:
        write_report(report, Path(args.report))
        print(f"report: {args.report}")
    if args.bag:
        from dance.bag import write_bag

        write_bag(Path(args.bag), analysis, plan, performance)
        print(f"bag: {args.bag}")
    if args.video:
        print(f"video: {args.video}")
    if args.plot:
        from dance.plots import plot_plan

        plot_plan(analysis, plan, Path(args.plot))
        print(f"timeline: {args.plot}")
    return EXIT_ERROR if performance.stopped else EXIT_OK


def cmd_live(args: argparse.Namespace) -> int:
    reference = _reference_beats(args)
    library = _library(args)
    from dance.live import dance_live, live_report
    from music_analyzer.live.audio_input import open_input

    backend = _backend(args, library, realtime=True)  # the music plays in real time
    try:
        audio = open_input(args.input, clock=backend.now)
        where = f"on the servos at {args.port}" if args.port else "in MuJoCo"
        _say(f"listening to {audio.name}, dancing {where}")
        states: list[Any] = []  # MuJoCo qpos at VIDEO_FPS, for --video
        if args.video:
            from dance.errors import VideoError
            from dance.video import VIDEO_FPS

            scene = backend.scene()
            if scene is None:
                raise VideoError("--video renders the simulated robot: dance live without --port")
            next_frame = [0.0]

            def on_tick(t: float) -> None:
                while t >= next_frame[0]:  # music time: frame k shows the robot at k / VIDEO_FPS
                    states.append(scene[1].qpos.copy())
                    next_frame[0] += 1.0 / VIDEO_FPS
        run = dance_live(audio, library, backend, args.duration, on_tick=on_tick if args.video else None,
                         keep_audio=bool(args.video), latency_offset=_latency_offset(args))
        if args.video:
            _live_video(Path(args.video), backend, run, states)
        if args.port:
            from servo_driver.controller import ControlLoop, rest_and_torque_off
            from servo_driver.executor import TrajectoryExecutor

            executor = TrajectoryExecutor(library.robot.joints, initial=backend.read_states().position)
            rest_and_torque_off(ControlLoop(backend, executor), library.robot, backend.now,
                                lambda dt: backend.wait_until(backend.now() + dt))
    finally:
        backend.close()
    report = live_report(run, library, reference)
    lead = report["lead_ms"]
    print(f"{audio.name}: fell {report['fell']}, {report['predicted_beats']} beats predicted"
          + (f", lead median {lead['median']:.0f} ms (min {lead['min']:.0f} ms)" if lead["median"] is not None else "")
          + f", {report['bars_heard']} bars heard, clips: {', '.join(report['clips']) or 'none'}")
    if report["min_margin_ms"] is not None and report["min_margin_ms"] < 0:
        print(f"warning: the listener fell up to {report['max_lag_ms']:.0f} ms behind the music and beats reached"
              " the choreographer after they were due, so they were skipped: the machine was too slow or too busy",
              file=sys.stderr)
    truth = report["reference"]
    if truth is not None:
        motion = (truth.get("motion_offset_ms") or {}).get("median")
        dance = truth.get("dance")
        print(f"against the reference beats: locked in at {truth['lock_in_s']} s, beat F {truth['f_measure']:.3f} after it, "
              f"motion beat offset median {'n/a' if motion is None else f'{motion:.0f} ms'}"
              + (f"; after it bas {dance['bas']:.3f} (chance {dance['bas_chance']:.3f}), hit rate {dance['hit_rate']:.0%}, "
                 f"of the motion beats ({dance['density']:.2f} a beat) {dance['precision']:.0%} on a beat "
                 f"(chance {dance['precision_chance']:.0%})" if dance else ""))
    for fault in report["faults"]:
        print(f"fault: {fault}", file=sys.stderr)
    if report["input_error"]:
        print(f"input: {report['input_error']}", file=sys.stderr)
    if args.report:
        Path(args.report).write_text(json.dumps(report, indent=1) + "\n")
        print(f"report: {args.report}")
    if args.bag:
        from dance.bag import write_live_bag

        write_live_bag(Path(args.bag), run, library.robot.joints.names)
        print(f"bag: {args.bag}")
    return EXIT_ERROR if run.fell or report["input_error"] else EXIT_OK


def _live_video(path: Path, backend: Any, run: Any, states: list[Any]) -> None:
    """The simulated robot as it danced, with what it heard as the audio track."""
    import tempfile

    import soundfile as sf

    from dance.video import VideoWriter
    from music_analyzer.beat_features import SR

    with tempfile.TemporaryDirectory() as scratch:
        heard = Path(scratch) / "heard.wav"
        sf.write(heard, run.heard, SR)
        VideoWriter(path, backend, str(heard), 0.0).replay(states)
    print(f"video: {path}")


def cmd_calibrate(args: argparse.Namespace) -> int:
    from dance.calibration import CONFIG_FILE, write_latency_offset
    from dance.perform import perform

    analysis = _analysis(args)
    library = _library(args)
    plan = _plan(args, analysis, library)
    backend = _backend(args, library)
    where = f"the servos at {args.port}" if args.port else "MuJoCo"
    _say(f"calibrating {where}: dancing the first {args.duration:.0f} s of {Path(analysis.audio).name} and "
         "comparing commanded with measured motion beats")
    try:
        report = perform(analysis, plan, library, backend, progress=_progress("calibrating"), duration=args.duration,
                         torque_off_at_rest=bool(args.port)).report
    finally:
        backend.close()
    if report["lag_ms"] is None:
        raise CliError(f"no motion beats to compare in the first {args.duration:.0f} s of {analysis.audio}; "
                       "calibrate on a longer stretch (--duration) or another song")
    offset = -report["lag_ms"] / 1000.0
    path = Path(args.write) if args.write else CONFIG_FILE
    write_latency_offset(path, offset)
    print(f"{where}: motion lags the command by {report['lag_ms']:.1f} ms (median over "
          f"{report['beat_offset_ms']['accented_beats']:.0%} of the beats); wrote latency_offset: {offset:.4f} to {path}")
    return EXIT_OK


def cmd_demo(args: argparse.Namespace) -> int:
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    args.song, args.analysis = str(DEFAULT_SONG), None
    args.video = None if args.no_video else str(out / "dance.mp4")
    args.report, args.plot = str(out / "report.json"), str(out / "timeline.png")
    print(f"demo: the bundled song {DEFAULT_SONG.name}, performed in MuJoCo; outputs in {out}/")
    return cmd_perform(args)


def cmd_experiment(args: argparse.Namespace) -> int:
    from dance.experiment import corpus_songs, evaluation_songs, markdown, run, write

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    songs = [Path(s) for s in args.songs] if args.songs else [DEFAULT_SONG, *evaluation_songs(out / "songs")]
    if args.corpus:
        try:
            songs += corpus_songs(Path(args.corpus), args.corpus_songs, args.corpus_part)
        except FileNotFoundError as error:
            raise CliError(str(error)) from None
    for song in songs:
        if not song.is_file():
            raise CliError(f"{song}: no such song")
    library = _library(args)
    cache = out / "rows"
    if args.fresh and cache.is_dir():
        import shutil

        shutil.rmtree(cache)
    result = write(run(songs, library, _latency_offset(args), cache=cache, progress=_say), out)
    print(markdown(result["summary"]), end="")
    print(f"results: {out / 'experiment.json'}, table: {out / 'experiment.md'}, plot: {out / 'experiment.png'}")
    return EXIT_OK


def cmd_emulate_bus(args: argparse.Namespace) -> int:
    from dance_description import load_robot
    from servo_driver.dynamixel.config import load_bus_config
    from servo_driver.dynamixel.emulator import BusEmulator

    config = load_bus_config(args.config, baudrate=args.baudrate)
    config.arrays(load_robot(args.robot).joints.names)  # every joint of the robot has a servo
    with BusEmulator({s.id: s.model for s in config.servos}, baudrate=config.baudrate) as bus:
        print(bus.device, flush=True)
        _say(f"{len(config.servos)} emulated {', '.join(sorted({s.model for s in config.servos}))} servos at "
             f"{config.baudrate} baud on {bus.device}; point the driver at it (port:={bus.device}); Ctrl-C stops")
        try:
            while True:
                time.sleep(1.0)
        except KeyboardInterrupt:
            pass
    return EXIT_OK


def parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(prog="dance", description="Make a humanoid robot dance to recorded music (ROS-free).")
    sub = top.add_subparsers(dest="command", metavar="COMMAND")

    def song_args(p: argparse.ArgumentParser, song: bool = True) -> None:
        if song:
            p.add_argument("song", nargs="?", default=str(DEFAULT_SONG), help="audio file (default: the bundled song)")
        p.add_argument("--clusters", type=int, default=MUSIC_ANALYZER["n_clusters"].default, metavar="N",
                       help="structure clusters (0: automatic)")

    def plan_args(p: argparse.ArgumentParser) -> None:
        p.add_argument("--analysis", metavar="A.json", help="reuse an analysis JSON instead of analysing the song")
        p.add_argument("--solver", default=DANCE_PLANNER["solver"].default, choices=DANCE_PLANNER["solver"].choices)
        p.add_argument("--baseline", choices=["lowest", "random", "beat-intensity"], help="plan a baseline instead")
        p.add_argument("--weights", metavar="W", help="criterion weights, e.g. beat=1,repetition=1,intensity=1,transition=1,connectivity=1")
        p.add_argument("--seed", type=int, default=0, help="seed of the random baseline and the genetic solver")
        p.add_argument("--robot", default=ROBOT.default, help=f"robot description name or folder (default {ROBOT.default})")
        p.add_argument("--clips", action="append", metavar="DIR", help="clip folder, or a bundled section: composed, mocap (repeatable; default: composed)")
        p.add_argument("--motion-graph", type=int, default=0, metavar="N",
                       help="also offer N clips composed on the motion graph (bar-long pieces joined where poses and velocities meet)")
        p.add_argument("--no-physics-check", action="store_true",
                       help="skip playing the plan in MuJoCo first (by default a clip the robot falls in is replanned)")

    p = sub.add_parser("analyze", help="beats, segments, features and structure of a song")
    song_args(p)
    p.add_argument("--json", metavar="OUT.json")
    p.add_argument("--plot", metavar="OUT.png")
    p.set_defaults(func=cmd_analyze)

    p = sub.add_parser("clips", help="list the motion library with its features; --check plays every clip in MuJoCo")
    p.add_argument("--json", metavar="OUT.json")
    p.add_argument("--plot", metavar="OUT.png", help="the intensity/span/density spread")
    p.add_argument("--check", action="store_true", help="physical feasibility of every clip in MuJoCo")
    p.add_argument("--only", action="append", metavar="CLIP", help="check only these clips (repeatable)")
    p.add_argument("--robot", default=ROBOT.default, help=f"robot description name or folder (default {ROBOT.default})")
    p.add_argument("--clips", action="append", metavar="DIR")
    p.set_defaults(func=cmd_clips)

    p = sub.add_parser("import-bvh", help="retarget BVH dance takes to the robot: clips of whole bars that pass the physics check")
    p.add_argument("files", nargs="+", metavar="FILE", help="BVH takes")
    p.add_argument("--out", required=True, metavar="FOLDER", help="the folder the clips (.yaml) are written to")
    p.add_argument("--map", metavar="MAP.yaml", help="landmark: joint name, for a skeleton whose names and shape are not recognised")
    p.add_argument("--bpm", type=float, help="the motion's tempo (default: from its kinematic beats)")
    p.add_argument("--bars", type=int, default=4, choices=range(1, 9), metavar="1..8",
                   help="bars of four beats per clip (default 4: sixteen beats)")
    p.add_argument("--name", help="the clips' name stem (default: the file's stem)")
    p.add_argument("--dwell", type=float, metavar="D",
                   help="slow the motion to 1 - D of the dancer's speed at every count, so each count is a stop (0 <= D < 1; "
                        "default motion_library.mocap.importer.DWELL, 0.6; 0: the take's own timing)")
    p.add_argument("--json", metavar="REPORT", help="write the import report (per clip: attempt, direction error) as JSON")
    p.add_argument("--robot", default=ROBOT.default, help=f"robot description name or folder (default {ROBOT.default})")
    p.set_defaults(func=cmd_import_bvh)

    p = sub.add_parser("plan", help="choose clips for every segment and synthesise the trajectory")
    song_args(p)
    plan_args(p)
    p.add_argument("--json", metavar="OUT.json")
    p.add_argument("--plot", metavar="OUT.png", help="timeline of labels, clips and criteria")
    p.set_defaults(func=cmd_plan)

    def backend_args(p: argparse.ArgumentParser) -> None:
        where = p.add_mutually_exclusive_group()
        where.add_argument("--sim", dest="port", action="store_const", const=None, help="perform in MuJoCo (the default)")
        where.add_argument("--port", metavar="DEV", help="perform on Dynamixel servos at this serial port")
        p.add_argument("--config", default=DYNAMIXEL_DRIVER["config"].default, help="driver config with --port: a file or a shipped name")
        p.add_argument("--baudrate", type=int, help="with --port: override the config's baud rate")

    def perform_args(p: argparse.ArgumentParser) -> None:
        plan_args(p)
        backend_args(p)
        p.add_argument("--report", metavar="OUT.json")
        p.add_argument("--bag", metavar="OUT", help="a rosbag2 (MCAP) folder: analysis, plan, trajectory, joint states")
        p.add_argument("--plot", metavar="OUT.png", help="the plan timeline")
        p.add_argument("--duration", type=float, metavar="S", help="dance only the first S seconds of the song")
        p.add_argument("--latency-offset", type=float, metavar="S",
                       help="s the audio lags behind the servos (default: music_player.yaml's, written by dance calibrate)")
        p.add_argument("--reference-beats", metavar="FILE",
                       help="the song's true beats (.beats/.txt: time [bar position] a line; or a corpus .json): "
                            "the report measures the dance against them too")

    p = sub.add_parser("perform", help="analyse, plan and dance a song in MuJoCo or on Dynamixel servos")
    song_args(p)
    perform_args(p)
    p.add_argument("--video", metavar="OUT.mp4", help="render the simulated robot with the song as audio")
    p.set_defaults(func=cmd_perform)

    p = sub.add_parser("live", help="dance to music as it is heard: a sound device, or a file played at real-time speed")
    p.add_argument("--input", default="default", metavar="DEV|FILE",
                   help="a sound device (name or index; default: the default input) or an audio file played in real time")
    p.add_argument("--robot", default=ROBOT.default, help=f"robot description name or folder (default {ROBOT.default})")
    p.add_argument("--clips", action="append", metavar="DIR", help="clip folder, or a bundled section: composed, mocap (repeatable)")
    backend_args(p)
    p.add_argument("--duration", type=float, metavar="S", help="stop listening after S seconds")
    p.add_argument("--report", metavar="OUT.json")
    p.add_argument("--video", metavar="OUT.mp4", help="the simulated robot, rendered after the dance, with what it heard")
    p.add_argument("--latency-offset", type=float, metavar="S", help="default: music_player.yaml's, written by dance calibrate")
    p.add_argument("--bag", metavar="OUT", help="a rosbag2 (MCAP) folder: /joint_states and /music/beat_prediction")
    p.add_argument("--reference-beats", metavar="FILE", help="the input file's true beats: the report scores the dance against them")
    p.set_defaults(func=cmd_live)

    p = sub.add_parser("calibrate", help="measure the backend's motion lag and write latency_offset into the config")
    song_args(p)
    plan_args(p)
    backend_args(p)
    p.add_argument("--duration", type=float, default=20.0, metavar="S", help="seconds of the song to dance (default 20)")
    p.add_argument("--write", metavar="FILE", help="the music_player parameter file to write (default: the dance package's)")
    p.set_defaults(func=cmd_calibrate)

    p = sub.add_parser("experiment", help="the paper's experiment: our plans against the baselines over a song set, danced in MuJoCo")
    p.add_argument("songs", nargs="*", help="songs (default: the bundled song and the ten rendered MIDI evaluation songs)")
    p.add_argument("--out", default="experiment-output", help="output folder (default: experiment-output)")
    p.add_argument("--fresh", action="store_true", help="dance every song again (default: reuse OUT/rows of unchanged songs)")
    p.add_argument("--corpus", metavar="DIR", help="also dance held-out songs of the evaluation corpus built here")
    p.add_argument("--corpus-songs", type=int, default=12, metavar="N",
                   help="how many of them, its sources in turn: MMA, folk, Blupi (default 12)")
    p.add_argument("--corpus-part", choices=HELD_OUT_PARTS, default="heldout",
                   help="which held-out sample of the corpus (default heldout)")
    p.add_argument("--latency-offset", type=float, metavar="S", help="default: music_player.yaml's, written by dance calibrate")
    p.add_argument("--robot", default=ROBOT.default, help=f"robot description name or folder (default {ROBOT.default})")
    p.add_argument("--clips", action="append", metavar="DIR")
    p.set_defaults(func=cmd_experiment)

    p = sub.add_parser("emulate-bus", help="a Dynamixel bus emulator on a pseudo-terminal; prints its device path")
    p.add_argument("--config", default=DYNAMIXEL_DRIVER["config"].default, help="driver config: a file or a shipped name")
    p.add_argument("--baudrate", type=int, help="override the config's baud rate")
    p.add_argument("--robot", default=ROBOT.default, help=f"robot description name or folder (default {ROBOT.default})")
    p.set_defaults(func=cmd_emulate_bus)

    p = sub.add_parser("demo", help="perform the bundled song in MuJoCo: video, timeline and report")
    song_args(p, song=False)
    perform_args(p)
    p.add_argument("--out", default="demo-output", help="output folder (default: demo-output)")
    p.add_argument("--no-video", action="store_true", help="skip rendering the video")
    p.set_defaults(func=cmd_demo)
    return top


def _user_errors() -> tuple[type[Exception], ...]:
    """The errors that are the user's input, said in one line: every package's base class, from
    modules that import nothing, so a command starts without loading the others."""
    from dance.errors import DanceError
    from dance_description.errors import RobotError
    from dance_planner.errors import PlanningError
    from motion_library.errors import MotionLibraryError
    from music_analyzer.errors import AnalysisError
    from servo_driver.errors import ServoDriverError, TrajectoryRejected

    return (DanceError, RobotError, PlanningError, MotionLibraryError, AnalysisError, ServoDriverError, TrajectoryRejected)


def main(argv: list[str] | None = None) -> int:
    # offscreen rendering on the CPU; MuJoCo reads this when it is first imported
    os.environ.setdefault("MUJOCO_GL", "osmesa")
    args = parser().parse_args(argv)
    if not getattr(args, "func", None):
        parser().print_help()
        return EXIT_USAGE
    user_errors = _user_errors()
    try:
        return int(args.func(args))
    except BrokenPipeError:  # the reader went away (dance plan | head): stop quietly
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return EXIT_OK
    except user_errors as error:
        print(f"dance {args.command}: error: {error}", file=sys.stderr)
        return EXIT_ERROR
    except KeyboardInterrupt:
        print(f"dance {args.command}: interrupted", file=sys.stderr)
        return 130

if __name__ == "__main__":
    raise SystemExit(main())
