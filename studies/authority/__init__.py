"""The control-authority study: where feedback has authority over the RHES (docs/CONTROL.md)."""
