"""Joint names as words (rsmt.motion.names): one reading shared by skeleton descriptions, mirroring and retargeting."""

from pathlib import Path

from rsmt.motion.bvh import read_bvh
from rsmt.motion.names import side, side_pairs, tokens, word

DATA = Path(__file__).parent / "data"


def test_tokens_sides_and_words_in_every_convention():
    assert tokens("mixamorig:LeftForeArm") == ["left", "fore", "arm"]
    assert tokens("LHipJoint") == ["l", "hip", "joint"]
    assert tokens("Shoulder_L") == ["shoulder", "l"]
    assert [side(n) for n in ("LeftHand", "Hand_R", "l_hand", "RThumb", "Spine1", "Hips")] == \
        ["left", "right", "left", "right", None, None]
    assert word("mixamorig:RightHandIndex2") == "handindex"


def test_side_pairs_on_the_cmu_and_mixamo_skeletons():
    cmu = read_bvh(DATA / "cmu" / "01_01.bvh").skeleton().names
    pairs = side_pairs(cmu)
    assert ("LHipJoint", "RHipJoint") in pairs and ("LeftFoot", "RightFoot") in pairs
    assert len(pairs) == 12 and all(side(a) == "left" and side(b) == "right" for a, b in pairs)
    mixamo = read_bvh(DATA / "mixamo" / "idle.bvh").skeleton().names
    pairs = side_pairs(mixamo)
    assert len(pairs) == 24 and ("mixamorig:LeftHandIndex1", "mixamorig:RightHandIndex1") in pairs
    assert not {n for p in pairs for n in p} & {"mixamorig:Hips", "mixamorig:Neck", "mixamorig:Head"}
