"""A planar train built again in 3-D with its out-of-plane coordinates held: the planar
limit the 3-D tests compare with (one definition for test_three_d, test_campbell_3d and
test_noise_3d)."""

import tomllib

import geartrain as gt
from geartrain.model.trainfile import from_dict

OUT_OF_PLANE = ("z", "theta_x", "theta_y")


def held_3d(train):
    """``train`` again with ``dimension = "3d"`` and every body's z, theta_x, theta_y
    held (``fixed``): the planar limit."""
    doc = tomllib.loads(gt.dumps(train))
    doc["dimension"] = "3d"
    for section in ("gears", "rings", "carriers"):
        for table in doc.get(section, {}).values():
            table["fixed"] = list(dict.fromkeys(list(table.get("fixed", [])) + list(OUT_OF_PLANE)))
    return from_dict(doc)
