"""Imitation data: collection by the expert, the on-disk format, the torch dataset."""
