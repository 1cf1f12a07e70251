"""Shared code of Pontoon's command-line tools (tools/water_entry, tools/wedge_deck, ...).

Only the Python standard library is used, so the tools run on a plain Debian python3.
"""

__all__ = ["bigdeck", "kfile", "water_entry", "wedge"]
