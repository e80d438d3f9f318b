#!/usr/bin/env python3
"""Mutation run: damaged copies of the shared models through `archcollage info`.

Each input is a copy of one model file of a format Assimp reads (OBJ, glTF,
GLB, DAE, PLY, STL, FBX, 3DS, OFF) with one to three mutations: byte flips,
bit flips, truncation, a splice from another file of the format, huge or
special numbers where the file keeps counts and sizes (text numbers; 32-bit
words of binary headers), a repeated or deleted chunk. Sometimes the
mutation goes to a companion (a glTF's .bin, an OBJ's .mtl) instead. Every
input runs `archcollage info FILE --json` with a per-input timeout and is
counted as:

  loaded        exit 0 with sound JSON (faces > 0, finite bounding box)
  error         exit non-zero with a message naming the file
  worker died   an error saying the import worker crashed, gave up or ran
                out of memory (allowed: the worker exists to die)
  crash         the CLI itself died of a signal, or aborted (terminate,
                sanitizer report)
  hang          the CLI ran past the timeout
  garbage       exit 0 with unsound output, or an error naming no file

Crashing, hanging and garbage inputs are kept under OUT/findings/.
The run is deterministic for a seed. Exit status 1 when any crash, hang or
garbage was seen.

  scripts/mutation-run.py --exe build/default/app/archcollage --count 10000 --jobs 2

Formats are drawn uniformly, then a model of the format, so the six FBX
files do not crowd out the one PLY.
"""
import argparse
import concurrent.futures
import json
import math
import os
import random
import re
import shutil
import subprocess
import sys
import threading
import time
from pathlib import Path

FORMATS = (".obj", ".gltf", ".glb", ".dae", ".ply", ".stl", ".fbx", ".3ds", ".off")
TEXT_FORMATS = (".obj", ".gltf", ".dae", ".off", ".mtl")
SPECIAL_TEXT = [b"4294967295", b"4294967296", b"2147483647", b"2147483648", b"-1", b"0", b"-2147483648",
                b"99999999999999999999", b"1e38", b"-1e38", b"3.5e38", b"nan", b"inf", b"-inf", b"1e-45",
                b"65535", b"65536", b"16777217"]
SPECIAL_WORDS = [0xFFFFFFFF, 0x7FFFFFFF, 0x80000000, 0x00010000, 0x10000000, 0, 0xFFFF, 0x01000000]
NUMBER = re.compile(rb"-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")


def base_models(models_dir, max_bytes):
    """(model file, [companion files in its folder]) for every model of the formats."""
    out = []
    for path in sorted(Path(models_dir).rglob("*")):
        if not path.is_file() or path.suffix.lower() not in FORMATS or path.stat().st_size > max_bytes:
            continue
        companions = []
        if path.suffix.lower() in (".obj", ".gltf"):
            text = path.read_bytes()
            for other in sorted(path.parent.iterdir()):
                if other.is_file() and other != path and other.name.encode() in text:
                    companions.append(other)
        out.append((path, companions))
    return out


def mutate(data, rng, donors):
    """One mutation of the bytes; returns (bytes, description)."""
    n = len(data)
    kind = rng.choice(["flip", "bits", "truncate", "splice", "numbers", "numbers", "repeat", "delete"])
    b = bytearray(data)
    if n == 0:
        return bytes(rng.randbytes(rng.randint(1, 64))), "random"
    if kind == "flip":
        for _ in range(rng.randint(1, 16)):
            b[rng.randrange(n)] = rng.randrange(256)
    elif kind == "bits":
        for _ in range(rng.randint(1, 8)):
            b[rng.randrange(n)] ^= 1 << rng.randrange(8)
    elif kind == "truncate":
        # Half the cuts fall in the first 4 KiB, where headers and counts are.
        cut = rng.randrange(min(n, 4096)) if rng.random() < 0.5 else rng.randrange(n)
        return bytes(b[:cut]), f"truncate@{cut}"
    elif kind == "splice":
        donor = rng.choice(donors)
        start = rng.randrange(len(donor))
        chunk = donor[start:start + rng.randint(1, 4096)]
        at = rng.randrange(n)
        if rng.random() < 0.5:
            b[at:at + len(chunk)] = chunk
        else:
            b[at:at] = chunk
    elif kind == "numbers":
        if rng.random() < 0.6 and (b[:1] in (b"{", b"<", b"#", b"v", b"o", b"m", b"p", b"s", b"O", b"g")):
            window = rng.randrange(max(1, n - 65536)) if n > 65536 else 0
            found = list(NUMBER.finditer(data, window, window + 65536))
            if found:
                for m in sorted(rng.sample(found, min(len(found), rng.randint(1, 4))), key=lambda m: -m.start()):
                    b[m.start():m.end()] = rng.choice(SPECIAL_TEXT)
                return bytes(b), "numbers(text)"
        for _ in range(rng.randint(1, 4)):
            limit = min(n, 4096) if rng.random() < 0.7 else n
            at = rng.randrange(max(1, limit - 3)) & ~3
            b[at:at + 4] = rng.choice(SPECIAL_WORDS).to_bytes(4, "little")
        kind = "numbers(binary)"
    elif kind == "repeat":
        start = rng.randrange(n)
        chunk = data[start:start + rng.randint(1, 2048)]
        times = rng.randint(2, max(2, min(512, (1 << 20) // max(1, len(chunk)))))
        b[start:start] = chunk * times
    elif kind == "delete":
        start = rng.randrange(n)
        del b[start:start + rng.randint(1, 4096)]
    return bytes(b), kind


def classify(result, path, timed_out):
    if timed_out:
        return "hang"
    rc, out, err = result.returncode, result.stdout, result.stderr
    text = err.decode(errors="replace")
    if rc < 0 or "terminate called" in text or "AddressSanitizer" in text or "runtime error:" in text:
        return "crash"
    if rc == 0:
        try:
            facts = json.loads(out)
            box = facts["bbox"]["min"] + facts["bbox"]["max"]
            if facts["faces"] > 0 and all(isinstance(x, (int, float)) and math.isfinite(x) for x in box):
                return "loaded"
        except (ValueError, KeyError, TypeError):
            pass
        return "garbage"
    if path.name not in text:
        return "garbage"
    if "crashed" in text or "gave up" in text or "ran out of the memory" in text or "ran out of memory" in text:
        return "worker died"
    return "error"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default="build/default/app/archcollage")
    ap.add_argument("--models", default=str(Path(__file__).resolve().parent.parent.parent / "shared" / "models"))
    ap.add_argument("--count", type=int, default=10000)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=30.0, help="seconds an input may take the CLI")
    ap.add_argument("--worker-seconds", type=int, default=5, help="ARCHCOLLAGE_IMPORT_SECONDS for the CLI")
    ap.add_argument("--worker-memory-mb", type=int, default=2048, help="ARCHCOLLAGE_IMPORT_MEMORY_MB for the CLI")
    ap.add_argument("--max-model-bytes", type=int, default=4_000_000, help="larger models are left out")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default="build/mutation-run")
    args = ap.parse_args()

    models = base_models(args.models, args.max_model_bytes)
    if not models:
        sys.exit(f"no models under {args.models}")
    contents = {p: p.read_bytes() for m, comps in models for p in [m] + comps}
    by_format = {}
    for m, _ in models:
        by_format.setdefault(m.suffix.lower(), []).append(contents[m])
    formats = sorted(by_format)
    out = Path(args.out).resolve()
    shutil.rmtree(out, ignore_errors=True)
    (out / "findings").mkdir(parents=True)
    env = dict(os.environ, ARCHCOLLAGE_IMPORT_SECONDS=str(args.worker_seconds),
               ARCHCOLLAGE_IMPORT_MEMORY_MB=str(args.worker_memory_mb))
    exe = str(Path(args.exe).resolve())
    counts, per_format, samples, lock = {}, {}, {}, threading.Lock()
    seconds = []

    def run_one(i):
        rng = random.Random(args.seed * 1_000_003 + i)
        # A format first, then one of its models: each format gets its share.
        fmt = formats[rng.randrange(len(formats))]
        model, companions = rng.choice([mc for mc in models if mc[0].suffix.lower() == fmt])
        ext = model.suffix.lower()
        slot = out / "inputs" / str(i % (4 * args.jobs)) / str(i)
        slot.mkdir(parents=True)
        target = model
        if companions and rng.random() < 0.15:
            target = rng.choice(companions)
        files = {p: contents[p] for p in [model] + companions}
        data, steps = files[target], []
        for _ in range(rng.choice([1, 1, 1, 2, 3])):
            data, what = mutate(data, rng, by_format.get(target.suffix.lower(), [data]))
            steps.append(what)
        files[target] = data
        for p, bytes_ in files.items():
            (slot / p.name).write_bytes(bytes_)
        path = slot / model.name
        start = time.monotonic()
        timed_out = False
        try:
            result = subprocess.run([exe, "info", str(path), "--json"], capture_output=True, timeout=args.timeout,
                                    env=env, cwd=slot)
        except subprocess.TimeoutExpired:
            result, timed_out = None, True
        took = time.monotonic() - start
        verdict = classify(result, path, timed_out)
        if verdict in ("crash", "hang", "garbage"):
            keep = out / "findings" / f"{i}-{verdict}"
            shutil.copytree(slot, keep)
            (keep / "what.txt").write_text(
                f"model {model}\nmutated {target.name}: {', '.join(steps)}\n" +
                ("" if result is None else f"rc {result.returncode}\nstderr:\n{result.stderr.decode(errors='replace')}\n"
                 f"stdout:\n{result.stdout.decode(errors='replace')[:2000]}\n"))
        shutil.rmtree(slot, ignore_errors=True)
        with lock:
            counts[verdict] = counts.get(verdict, 0) + 1
            per_format.setdefault(ext, {}).setdefault(verdict, 0)
            per_format[ext][verdict] += 1
            seconds.append(took)
            if result is not None and result.returncode != 0:
                first = result.stderr.decode(errors="replace").strip().splitlines()[:1]
                bucket = samples.setdefault(f"{ext} {verdict}", [])
                if first and len(bucket) < 5:
                    bucket.append(first[0].replace(str(slot) + "/", "")[:300])
        return verdict

    # The harness itself: every model as it is must load, or the counts mean nothing.
    for model, companions in models:
        slot = out / "inputs" / "unmutated"
        slot.mkdir(parents=True, exist_ok=True)
        for p in [model] + companions:
            (slot / p.name).write_bytes(contents[p])
        r = subprocess.run([exe, "info", str(slot / model.name), "--json"], capture_output=True, env=env, cwd=slot)
        if classify(r, slot / model.name, False) != "loaded":
            sys.exit(f"{model} does not load unmutated: {r.stderr.decode(errors='replace')}")
        shutil.rmtree(slot)

    started = time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for k, _ in enumerate(pool.map(run_one, range(args.count)), 1):
            if k % 500 == 0 or k == args.count:
                with lock:
                    print(f"{k}/{args.count} in {time.monotonic() - started:.0f}s: {counts}", flush=True)
    seconds.sort()
    summary = {
        "inputs": args.count, "jobs": args.jobs, "timeout_s": args.timeout, "worker_seconds": args.worker_seconds,
        "worker_memory_mb": args.worker_memory_mb, "seed": args.seed, "models": [str(m) for m, _ in models],
        "wall_s": round(time.monotonic() - started, 1), "counts": counts, "per_format": per_format,
        "median_s": round(seconds[len(seconds) // 2], 3), "max_s": round(seconds[-1], 2),
        "sample_messages": samples,
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    print(json.dumps(summary, indent=2))
    bad = sum(counts.get(k, 0) for k in ("crash", "hang", "garbage"))
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
