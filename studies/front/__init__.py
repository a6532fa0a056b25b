"""The front study: power against ride, fixed settings, rules and learned policies (docs/FRONT.md)."""
