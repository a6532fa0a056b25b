"""The robustness study: policies on cars and roads they were not trained on (docs/evaluation/ROBUSTNESS.md)."""
