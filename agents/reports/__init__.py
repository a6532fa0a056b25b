"""Reports of the studies: markdown and figures, written from the studies' results."""
