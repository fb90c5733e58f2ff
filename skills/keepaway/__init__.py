"""Keepaway (seed 001, chapter 4.2-4.4): token-passing roles, supporter positioning, ball states.

``token`` is the role-switching protocol (plain code); ``positioning`` the supporter's
places; ``roles`` the Attacker and Supporter action trees; ``baselines`` the keepaway
benchmark's reference keepers and the hand-coded takers.
"""

__all__: list[str] = []
