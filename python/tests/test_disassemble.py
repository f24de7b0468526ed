"""unbolt.disassemble(): the whole disassembly of a built-in, as a dict with numpy paths."""
import numpy as np
import pytest

import unbolt


def test_nested_boxes_come_out_in_their_forced_order():
    result = unbolt.disassemble("nested-boxes", seed=2)
    assert result["success"]
    assert result["order"] == ["lid-0", "lid-1", "lid-2", "box-2", "box-1"]
    for step in result["steps"]:
        assert isinstance(step["path"], np.ndarray) and step["path"].shape[1] == 3
        np.testing.assert_array_equal(step["path"][0], [0, 0, 0])
        assert step["triangle_check"]["valid"]
    assert {"part": "lid-1", "after": ["lid-0"]} in result["precedence"]


def test_unknown_builtin_is_an_input_error():
    with pytest.raises(unbolt.InputError):
        unbolt.disassemble("no-such-assembly")
