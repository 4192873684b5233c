"""Encounters drawn from the MIT Lincoln Laboratory airspace encounter models.

``model_file`` reads and checks a parameter file (the shipped correlated and uncorrelated
models, or any file of the same format); ``sampler`` draws from its Bayesian networks,
vectorised: the initial network by ancestral sampling, the dynamic network once per second,
within-bin resampling, and values drawn uniformly within their bins.
"""

from pathlib import Path

DATA = Path(__file__).resolve().parent / "data"
CORRELATED = DATA / "cor_v1.txt"
UNCORRELATED = DATA / "uncor_1200code_v2p1.txt"
