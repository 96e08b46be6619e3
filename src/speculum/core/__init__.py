"""Core: the numba configuration, vector math and transforms, colour encoding."""
