"""worlds-flow: language-guided aerial search over a Structured World State (the WORLDS method)."""

__version__ = "0.1.0"
