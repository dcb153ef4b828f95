"""Joint names as words: the one reading of a joint's name that skeleton descriptions, mirroring, the renderer and the
retargeter share (word tokens, the side a name says, left/right pairs).

Conventions read: ``LeftHand``/``RightHand``, ``Hand_L``/``Hand_R``, ``l_hand``/``r_hand``, ``LHipJoint``/``RHipJoint``,
``Hand.L``, namespaces (``mixamorig:LeftHandIndex1``, ``Armature|Hips``).
"""

from __future__ import annotations

import re

SIDE_TOKENS = ("left", "right", "l", "r")


def tokens(name: str) -> list[str]:
    """Lower-case word tokens of a joint name: namespace prefixes (``mixamorig:``) dropped, camelCase and
    separators split (``LHipJoint`` → l hip joint, ``Shoulder_L`` → shoulder l)."""
    name = name.rsplit(":", 1)[-1].rsplit("|", 1)[-1]
    name = re.sub(r"([a-z0-9])([A-Z])", r"\1 \2", name)
    name = re.sub(r"([A-Z]+)([A-Z][a-z])", r"\1 \2", name)
    name = re.sub(r"(?<=[a-zA-Z])(?=\d)|(?<=\d)(?=[a-zA-Z])", " ", name)
    return [t for t in re.split(r"[^a-zA-Z0-9]+", name.lower()) if t]


def side(name: str) -> str | None:
    """``"left"``, ``"right"`` or None: the side a joint's name says."""
    toks = tokens(name)
    if "left" in toks or "l" in toks:
        return "left"
    if "right" in toks or "r" in toks:
        return "right"
    return None


def word(name: str) -> str:
    """The name without side tokens or digits, joined: ``mixamorig:LeftForeArm`` → ``forearm``."""
    return "".join(t for t in tokens(name) if t not in SIDE_TOKENS and not t.isdigit())


def side_pairs(names: list[str]) -> list[tuple[str, str]]:
    """(left, right) joint pairs whose names differ only in their side token, in any of the usual conventions
    (``LeftHand``/``RightHand``, ``Hand_L``/``Hand_R``, ``LHipJoint``/``RHipJoint``, ``mixamorig:LeftHandIndex1``), in
    the order of the left joints."""
    def key(n):
        return (n.rsplit(":", 1)[0] if ":" in n else "", tuple(t for t in tokens(n) if t not in SIDE_TOKENS))

    rights = {key(n): n for n in names if side(n) == "right"}
    return [(n, rights[key(n)]) for n in names if side(n) == "left" and key(n) in rights]
