#!/usr/bin/python3
"""Plain numpy FCRBM generation step: the benchmark's reference (`groovenet bench --numpy-script`).

Reads a GrooveNet model file (.gnm: magic, version, JSON header, 64-byte aligned float32
little-endian row-major tensors) and times Taylor's generation step in the model's factored
form, as one would write it in numpy: per frame the dynamic biases, then `gibbs` iterations of
sampled hidden units and mean visible units, and a final mean-field pass. The inputs follow the
same formulas as the C++ bench (history 0.5 sin(0.37 d + 0.11 n), context sin(0.1 t + 0.5 k)).
Its random numbers are numpy's, so its frames are not compared, only its speed.

Prints: numpy_ms_per_frame=<median over rounds>
"""
import argparse
import json
import struct
import sys
import time

import numpy as np


def load_model(path):
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < 16 or data[:8] != b"GRVNFCRB":
        sys.exit(f"{path}: not a GrooveNet model file")
    version, header_bytes = struct.unpack_from("<II", data, 8)
    if version != 1:
        sys.exit(f"{path}: format version {version} is not supported")
    header = json.loads(data[16:16 + header_bytes].decode("utf-8"))
    start = (16 + header_bytes + 63) // 64 * 64
    tensors = {}
    for t in header["tensors"]:
        count = int(np.prod(t["shape"]))
        tensors[t["name"]] = np.frombuffer(data, dtype="<f4", count=count, offset=start + t["offset"]).reshape(t["shape"])
    return header, tensors


def sigmoid(x):
    return 1.0 / (1.0 + np.exp(-x))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("model")
    parser.add_argument("--frames", type=int, default=100)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--gibbs", type=int, default=30)
    args = parser.parse_args()

    header, t = load_model(args.model)
    dims = header["dims"]
    D, N, K = dims["visible"], dims["order"], dims["context"]
    a, b = t["a"], t["b"]
    Wv, Wh, Wy = t["Wv"], t["Wh"], t["Wy"]
    Ap, Ay, Av = t["Ap"], t["Ay"], t["Av"]
    Bp, By, Bh = t["Bp"], t["By"], t["Bh"]
    rng = np.random.default_rng(1)

    n_idx, d_idx = np.meshgrid(np.arange(N), np.arange(D), indexing="ij")
    history0 = (0.5 * np.sin(0.37 * d_idx + 0.11 * n_idx)).astype(np.float32).reshape(-1)  # oldest first
    contexts = np.sin(0.1 * np.arange(args.frames)[:, None] + 0.5 * np.arange(K)[None, :]).astype(np.float32)
    if dims["labels"] > 0:
        contexts = t["L"][np.arange(args.frames) % dims["labels"]]

    per_frame = []
    for r in range(args.rounds + 1):
        past = history0.copy()
        start = time.perf_counter()
        for frame in range(args.frames):
            y = contexts[frame]
            gy = y @ Wy
            a_hat = a + Av @ ((past @ Ap) * (y @ Ay))
            b_hat = b + Bh @ ((past @ Bp) * (y @ By))
            v = past[-D:] + 0.05 * rng.standard_normal(D, dtype=np.float32)
            for _ in range(args.gibbs):
                h_prob = sigmoid(b_hat + Wh @ ((v @ Wv) * gy))
                h = (rng.random(h_prob.shape[0], dtype=np.float32) < h_prob).astype(np.float32)
                v = a_hat + Wv @ ((h @ Wh) * gy)
            h_prob = sigmoid(b_hat + Wh @ ((v @ Wv) * gy))
            v = a_hat + Wv @ ((h_prob @ Wh) * gy)
            past = np.concatenate([past[D:], v])
        elapsed = time.perf_counter() - start
        if r > 0:
            per_frame.append(1000.0 * elapsed / args.frames)
    per_frame.sort()
    print(f"numpy {np.__version__}, {args.gibbs} Gibbs iterations, {args.frames} frames x {args.rounds} rounds")
    print(f"numpy_ms_per_frame={per_frame[len(per_frame) // 2]:.4f}")


if __name__ == "__main__":
    main()
