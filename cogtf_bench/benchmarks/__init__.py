"""Speed benchmarks (`cogtf-bench bench ...`): the figures in docs/benchmarks.md come from here."""
