#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Turn bench/run_suite.sh's logs into the suite section of bench/RESULTS.md, with the weak-scaling
model (usage: suite_report.py LOGDIR MACHINE COMMIT RESULTS.md).

Weak-scaling model of a decomposed TLSPH run, n particles per rank, cubic subdomains in 3D:
  T(P) = n t_p + g(n) c_g + m(P) (k_msg lambda) + k_red log2(P) lambda
with t_p the one-rank time per particle-step (measured), g(n, P) = 6 (k - 1)/k w n^(2/3) the
ghosts of a subdomain of a k x k x k grid of ranks (k = P^(1/3); 6 (k-1)/k shared faces on
average, w ghost layers from the measured 2-rank ghost count; edges and corners left out), c_g the
exchange cost per ghost per step (measured: halo time / steps / ghosts on 2 ranks, which also
holds the copy and pack cost), m(P) = min(P - 1, 26) neighbours, k_msg = 6 messages per
neighbour and step (x, v forward; P L, F, failed forward: 5 arrays, each a send and a receive),
k_red = 3 reductions per step (dt, NaN guard, checkpoint and signal flags), lambda the measured
message latency. Efficiency E(P) = n t_p / T(P).
"""
import math
import os
import re
import sys


def parse(path):
    txt = open(path).read()
    d = {}
    m = re.search(r"(\d+) particles, dimension \d, (\d+) rank", txt)
    d["particles"], d["ranks"] = int(m.group(1)), int(m.group(2))
    m = re.search(r"done: (\d+) steps .* in ([\d.]+) s wall \(([\d.e+]+) particle-steps/s\)", txt)
    d["steps"], d["wall"], d["rate"] = int(m.group(1)), float(m.group(2)), float(m.group(3))
    m = re.search(r"memory peak [\d.]+ MiB = (\d+) bytes/particle", txt)
    d["bytes"] = int(m.group(1))
    m = re.search(r"load balance: busy time .* ([\d.]+) s to ([\d.]+) s over the ranks \((-?\d+) % imbalance", txt)
    if m:
        d["imbalance"] = int(m.group(3))
    m = re.search(r"rank 0: (\d+) owned particles, (\d+) ghosts \(halo fraction ([\d.]+)\), "
                  r"halo exchange ([\d.]+) s", txt)
    if m:
        d["owned"], d["ghosts"], d["frac"], d["halo"] = (int(m.group(1)), int(m.group(2)),
                                                        float(m.group(3)), float(m.group(4)))
    return d


def main():
    logdir, machine, commit, results = sys.argv[1:5]
    runs = {}
    for name in ["beam106k_np1", "beam106k_np2", "beam34k_np1", "beam34k_np2", "dam3d_np1",
                 "dam3d_np2", "rings_np1", "rings_np2", "gate_np1", "gate_np2"]:
        runs[name] = parse(os.path.join(logdir, name + ".log"))
    pp = dict(l.split() for l in open(os.path.join(logdir, "pingpong.log")))
    lam, bw = float(pp["latency_s"]), float(pp["bandwidth_Bps"])
    labels = {"beam106k": "TLSPH 3D beam, 220x22x22", "beam34k": "TLSPH 3D beam, 150x15x15",
              "dam3d": "WCSPH 3D dam break (0.1 s)", "rings": "rubber rings, pinball contact",
              "gate": "elastic gate, coupled (0.04 s)"}
    out = ["<!-- suite:begin (written by bench/run_suite.sh; edits here are overwritten) -->",
           "## Benchmark suite (issue 6)", "",
           "Machine: %s. Commit %s. Command: `bench/run_suite.sh build/sphfsi`. Ranks run "
           "with `mpirun --oversubscribe`, one per core. Imbalance: the most loaded rank's busy "
           "time (timed work less halo waits) over the mean." % (machine, commit), "",
           "| case | particles | ranks | steps | wall [s] | particle-steps/s per core | speed-up "
           "| bytes/particle | ghosts/owned (rank 0) | halo exchange [s] | imbalance |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, d in runs.items():
        base = name.split("_")[0]
        one = runs.get(base + "_np1")
        sp = "%.2fx" % (one["wall"] / d["wall"]) if d["ranks"] > 1 else "-"
        out.append("| %s | %s | %d | %d | %.2f | %.3g | %s | %s | %s | %s | %s |" % (
            labels[base], format(d["particles"], ","), d["ranks"], d["steps"], d["wall"],
            d["rate"] / d["ranks"], sp, format(d["bytes"], ","),
            "%.3f" % d["frac"] if "frac" in d else "-", "%.2f" % d["halo"] if "halo" in d else "-",
            "%d %%" % d["imbalance"] if "imbalance" in d else "-"))
    out += ["", "MPI on this machine (bench/pingpong.c, ranks 0-1): latency %.2e s, bandwidth "
            "%.2e B/s." % (lam, bw), ""]
    # the model, from the 106k beam
    one, two = runs["beam106k_np1"], runs["beam106k_np2"]
    t_p = one["wall"] / (one["steps"] * one["particles"])
    c_g = two["halo"] / (two["steps"] * two["ghosts"])
    # ghost layers w: the 2-rank cut is a plane of (ny nz) particles per layer
    nz = round((one["particles"] / 10) ** (1 / 3))  # 220 x 22 x 22: the cross-section side
    w = max(1, round(two["ghosts"] / (nz * nz)))
    out += ["Weak-scaling model (bench/suite_report.py): T(P) = n t_p + g(n, P) c_g + m(P) 6 "
            "lambda + 3 log2(P) lambda for n particles per rank on a k x k x k grid of ranks "
            "(k = P^(1/3)), g(n, P) = 6 (k-1)/k w n^(2/3) ghosts, m(P) = min(P-1, 26) "
            "neighbours; measured t_p = %.3e s per particle-step (1 rank), c_g = %.3e s per "
            "ghost and step (2 ranks: halo time / steps / ghosts; it holds the packing and the "
            "wait for the slower rank, so the model is pessimistic: copying a ghost's 200 bytes "
            "at the measured bandwidth takes %.1e s), w = %d ghost layers, lambda as above. "
            "Intra-node numbers: across nodes put the interconnect's latency and bandwidth."
            % (t_p, c_g, 200 / bw, w), "",
            "| particles per rank n | P = 2 | P = 8 | P = 64 | P = 1000 |", "|---|---|---|---|---|"]
    for n in [10_000, 50_000, 200_000, 1_000_000]:
        row = []
        for P in [2, 8, 64, 1000]:
            k = P ** (1 / 3)
            g = 6 * (k - 1) / k * w * n ** (2 / 3)
            T = n * t_p + g * c_g + min(P - 1, 26) * 6 * lam + 3 * math.log2(P) * lam
            row.append("%.3f" % (n * t_p / T))
        out.append("| %s | %s |" % (format(n, ","), " | ".join(row)))
    out += ["", "Efficiency E(P) = n t_p / T(P). The model leaves out load imbalance and the memory "
            "bandwidth two ranks share on one machine (the 33,750-particle beam's 2-rank speed-up "
            "is below its 106,480 one for these reasons, not the halo, which is %.1f %% of its "
            "wall). Bytes per particle on 2 ranks are rank 0's peak over its share: the peak holds the "
            "whole lattice every rank builds at setup before keeping its part (docs/parallel.md)."
            % (100 * runs["beam34k_np2"]["halo"] / runs["beam34k_np2"]["wall"]),
            "<!-- suite:end -->"]
    text = open(results).read()
    block = "\n".join(out) + "\n"
    if "<!-- suite:begin" in text:
        text = re.sub(r"<!-- suite:begin.*?<!-- suite:end -->\n", block, text, flags=re.S)
    else:
        text = text.rstrip("\n") + "\n\n" + block
    open(results, "w").write(text)
    print(block)


if __name__ == "__main__":
    main()
