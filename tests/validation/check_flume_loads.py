#!/usr/bin/env python3
"""Loads of solitary waves on the structure behind the seawall (issue #6, the paper's Fig. 9).

usage: check_flume_loads.py OUTDIR [OUTDIR...] [--structure-height 0.035] [--width B]
                            [--incident DIR [DIR...]]
Each OUTDIR is a run of input/flume_2d.yaml (or flume_3d_slab.yaml, with --width = the slab
width) with one wave height. Criteria: the peak gauge pressure grows monotonically over the
wave heights; each run's peak horizontal force lies between the hydrostatic estimate
rho g eta^2 B / 2 and Asakura's rho g (3 eta h_b - h_b^2 / 2) B (tsunagi_results.flume_loads).
eta is the peak inundation depth 5 cm in front of the structure; with --incident (runs of the
same waves without the structure, scripts/flume_study --incident) it is the depth there without
the structure, as Asakura defines it, and the depth with the structure is reported beside it.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
import tsunagi_results as tr

ap = argparse.ArgumentParser()
ap.add_argument("outdirs", nargs="+")
ap.add_argument("--structure-height", type=float, default=0.035)
ap.add_argument("--width", type=float)
ap.add_argument("--incident", nargs="+", metavar="DIR")
args = ap.parse_args()
r = tr.flume_loads(args.outdirs, structure_height=args.structure_height, width=args.width, incident=args.incident)
sys.exit(0 if tr.replay(r["report"]) else 1)
