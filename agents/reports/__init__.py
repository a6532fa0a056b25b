"""The report of docs/evaluation (evaluate.py): markdown and figures, written from the evaluation's results."""
