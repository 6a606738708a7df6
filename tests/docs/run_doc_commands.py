#!/usr/bin/env python3
"""Runs every shell block (```sh) of README.md and docs/*.md as printed, as a reader would after the
README's set-up: in a fresh folder that looks like a clone (a symlink to each of the source tree's entries,
`build` to the build folder), with HOME there too, the blocks of one file in order in one bash (so a block's
`export PATH=...` holds for the next ones), stopping at the first command that fails and naming its line.

A block may be preceded by a marker comment, invisible when the markdown is shown:
  <!-- doc-test: skip REASON -->          not run here; the reason says where it is run instead
  <!-- doc-test: needs NAME ... -->       run once stand-ins for NAME... are made (the text above the
                                           block tells the reader what they stand for); see STAND_INS
  <!-- doc-test: programs -->             each line's program and files exist, and a Google Benchmark
                                           program lists its benchmarks (benchmarks take minutes: bench/)
Blocks that need the shared data (../shared/data) are skipped, with a message, where it is absent.

    run_doc_commands.py SOURCE_DIR BUILD_DIR OUT_DIR [SHARED_DATA]
"""
import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

FENCE = re.compile(r"^```(\w*)\s*$")
MARKER = re.compile(r"^<!--\s*doc-test:\s*(\w+)\s*(.*?)\s*-->\s*$")


def render_painted_sphere(env, sandbox, shared):
    """scan.jpg: a photo of a painted sphere; here a render of a sphere in one of the shared matcaps."""
    png = sandbox / "scan_render.png"
    run(["airbrush_for_stand_ins", "render", "builtin:sphere:96", "--matcap", shared / "matcaps/blender/skin.png",
         "--no-lines", "--ortho", "--size", "640x480", "--background", "#303030", "-o", png], env)
    run(["convert", png, "-quality", "92", sandbox / "scan.jpg"], env)
    png.unlink()


# Each stand-in: where it goes (relative to the sandbox; ~ is its HOME) and how it is made.
STAND_INS = {
    "head.obj": lambda env, sandbox, shared: link(shared / "meshes/human/demosthenes_bust_lowres.obj",
                                                  sandbox / "head.obj"),
    "makehuman_base_hm08.obj": lambda env, sandbox, shared: link(
        shared / "meshes/human/makehuman_base_hm08.obj", sandbox / "makehuman_base_hm08.obj"),
    "~/matcaps/skin.png": lambda env, sandbox, shared: link(shared / "matcaps/blender/skin.png",
                                                            sandbox / "home/matcaps/skin.png"),
    "scan.jpg": render_painted_sphere,
}


def link(target, path):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.symlink_to(target)


def run(command, env, **kwargs):
    command = [str(c) for c in command]
    if command[0] == "airbrush_for_stand_ins":
        command[0] = env["AIRBRUSH_FOR_STAND_INS"]
    subprocess.run(command, env=env, check=True, **kwargs)


def blocks_of(markdown):
    """(line of the fence, language, marker verb, marker argument, text) for each fenced block."""
    lines = markdown.read_text().splitlines()
    found, i = [], 0
    while i < len(lines):
        fence = FENCE.match(lines[i])
        if not fence:
            i += 1
            continue
        start, language = i + 1, fence.group(1)
        end = next(j for j in range(i + 1, len(lines)) if lines[j].startswith("```"))
        marker = MARKER.match(lines[i - 1]) if i > 0 else None
        verb, argument = (marker.group(1), marker.group(2)) if marker else ("run", "")
        found.append((start, language, verb, argument, "\n".join(lines[i + 1:end])))
        i = end + 1
    return found


def check_programs(where, text, sandbox, env):
    """A `programs` block: every line's program and the files it names exist; benchmarks list themselves."""
    for line in text.splitlines():
        words = [w for w in shlex.split(line, comments=True) if "=" not in w.split("/")[0]]
        if not words:
            continue
        for word in words:
            if "/" in word and not (sandbox / word).exists() and not Path(word).exists():
                raise SystemExit(f"{where}: {line.strip()}: {word} does not exist")
        if Path(words[0]).name.startswith("bench_"):
            listed = subprocess.run([str(sandbox / words[0]), "--benchmark_list_tests"], env=env,
                                    capture_output=True, text=True, timeout=120)
            if listed.returncode != 0 or not listed.stdout.strip():
                raise SystemExit(f"{where}: {words[0]} --benchmark_list_tests failed: {listed.stderr.strip()}")


def make_sandbox(source, build, out):
    """A folder that looks like a fresh clone after the set-up: the source tree's entries and build/."""
    sandbox = out / "clone"
    shutil.rmtree(out, ignore_errors=True)
    (sandbox / "home").mkdir(parents=True)
    tracked = subprocess.run(["git", "-C", source, "ls-files"], capture_output=True, text=True, check=True)
    for entry in sorted({line.split("/")[0] for line in tracked.stdout.splitlines()}):
        (sandbox / entry).symlink_to(source / entry)
    (sandbox / "build").symlink_to(build)
    return sandbox


def script_for(markdown, blocks, sandbox, shared, env):
    """The bash script that runs the file's blocks in order, or None; prints what it skips."""
    parts = ["set -euo pipefail", "trap 'echo \"doc-test: failed in $DOC_BLOCK\" >&2' ERR"]
    name = markdown.name if markdown.parent.name != "docs" else f"docs/{markdown.name}"
    for line, language, verb, argument, text in blocks:
        if language != "sh":
            continue
        where = f"{name}:{line}"
        if verb == "skip":
            if not argument:
                raise SystemExit(f"{where}: a skipped block must say where it runs instead")
            print(f"{where}: not run here: {argument}")
            continue
        if verb == "programs":
            check_programs(where, text, sandbox, env)
            print(f"{where}: programs and files exist")
            continue
        if verb == "needs":
            if shared is None:
                print(f"{where}: skipped: needs {argument} and the shared data is absent")
                continue
            for need in argument.split():
                if need not in STAND_INS:
                    raise SystemExit(f"{where}: no stand-in for {need} (see STAND_INS)")
                STAND_INS[need](env, sandbox, shared)
        elif verb != "run":
            raise SystemExit(f"{where}: unknown doc-test marker '{verb}'")
        parts += [f"DOC_BLOCK='{where}'", f"echo '--- {where}' >&2", text]
    return "\n".join(parts) + "\n" if len(parts) > 2 else None


def main():
    if len(sys.argv) not in (4, 5):
        raise SystemExit(__doc__)
    source, build, out = (Path(a).absolute() for a in sys.argv[1:4])
    shared = Path(sys.argv[4]) if len(sys.argv) == 5 else source.parent / "shared" / "data"
    if not shared.is_dir():
        print(f"{shared} is absent: blocks that need the shared data are skipped")
        shared = None
    sandbox = make_sandbox(source, build, out)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "DISPLAY", "WAYLAND_DISPLAY")}
    env.update(HOME=str(sandbox / "home"), AIRBRUSH_FOR_STAND_INS=str(build / "bin" / "airbrush"),
               # pip builds in the existing build folder (setup.py), not afresh: the result is the same.
               AIRBRUSH_CMAKE_BUILD_DIR=str(build))
    for markdown in [source / "README.md", *sorted((source / "docs").glob("*.md"))]:
        script = script_for(markdown, blocks_of(markdown), sandbox, shared, env)
        if script:
            done = subprocess.run(["bash", "-c", script], cwd=sandbox, env=env, timeout=900)
            if done.returncode != 0:
                raise SystemExit(f"doc-test: {markdown.name}: a command failed (exit {done.returncode})")
    print("every shell block ran as printed")


if __name__ == "__main__":
    main()
