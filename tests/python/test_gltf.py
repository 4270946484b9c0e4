"""export_gltf: a binary glTF 2.0 file whose nodes, accessors and bounds match the scene."""
import json
import struct

import numpy as np
import pytest

import graspsim


def read_glb(path):
    """The JSON chunk and the binary chunk of a .glb file."""
    with open(path, "rb") as f:
        data = f.read()
    magic, version, length = struct.unpack_from("<4sII", data, 0)
    assert (magic, version, length) == (b"glTF", 2, len(data))
    json_length, json_type = struct.unpack_from("<II", data, 12)
    assert json_type == 0x4E4F534A  # "JSON"
    doc = json.loads(data[20:20 + json_length])
    bin_length, bin_type = struct.unpack_from("<II", data, 20 + json_length)
    assert bin_type == 0x004E4942  # "BIN\0"
    return doc, data[28 + json_length:28 + json_length + bin_length]


def node_bounds(doc, name):
    """min and max over the POSITION accessors of a node's mesh (the node's frame)."""
    node = next(n for n in doc["nodes"] if n["name"] == name)
    lo, hi = [], []
    for p in doc["meshes"][node["mesh"]]["primitives"]:
        a = doc["accessors"][p["attributes"]["POSITION"]]
        lo.append(a["min"])
        hi.append(a["max"])
    return np.min(lo, axis=0), np.max(hi, axis=0)


def test_export_final(mug, tmp_path):
    r = graspsim.analyze(mug, 12)
    path = tmp_path / "grasp.glb"
    graspsim.export_gltf(mug, 12, str(path), analysis=r)
    doc, _ = read_glb(path)
    assert doc["asset"]["version"] == "2.0"
    names = [n["name"] for n in doc["nodes"]]
    assert names[0] == "graspsim"
    for name in ["object", "hand", "contacts", "cones", "palm_frame"] + ["hand/" + l for l in mug.link_names]:
        assert name in names
    lo, hi = node_bounds(doc, "object")
    np.testing.assert_allclose(lo, mug.bbox[0], atol=1e-6)
    np.testing.assert_allclose(hi, mug.bbox[1], atol=1e-6)
    # The palm link sits at the analysis's palm pose (the root turns z up into y up).
    palm = next(n for n in doc["nodes"] if n["name"] == "hand/" + mug.link_names[0])
    np.testing.assert_allclose(palm["translation"], r.palm[:3, 3], atol=1e-9)


def test_export_rest_has_no_contacts(mug, tmp_path):
    path = tmp_path / "rest.gltf"
    graspsim.export_gltf(mug, mug.candidates()[12], str(path), posture="rest")
    with open(path) as f:
        doc = json.load(f)
    names = [n["name"] for n in doc["nodes"]]
    assert "hand" in names and "contacts" not in names and "cones" not in names


def test_bad_arguments(mug, tmp_path):
    with pytest.raises(ValueError, match="posture"):
        graspsim.export_gltf(mug, 12, str(tmp_path / "g.glb"), posture="open")
    with pytest.raises(ValueError, match=r"\.glb"):
        graspsim.export_gltf(mug, 12, str(tmp_path / "g.png"))
