"""The benchmarks, in one place: what ``harness bench`` measures and the scripts' timings.

``table`` (every speed target in one table, ``harness bench``), ``loop`` (bare JSBSim against
the harness's loop, start-up), ``scenario`` (``harness bench SCENARIO``), ``cpa`` (the
all-pairs CPA, ``python -m harness.bench.cpa``), ``bbo`` and ``bbo_encounters`` (chapter 5's
optimiser, on its problem and in flight), ``mdp`` (chapter 6's grid MDPs), ``plans`` (compute
per plan by method), ``campaign`` (Dask's and the dataset's costs), ``gym`` (the Gymnasium
environment's steps per second). Nothing in the pipeline imports this package.
"""
