"""The EXPECT message a passer says and a receiver reads (skills.keepaway.supporter)."""

import pytest

from skills.contract import Pose
from skills.keepaway.supporter import expect_message, heard_expect
from skills.radio_keys import EXPECT


def test_an_expect_message_reads_back_as_the_passers_rounded_pose():
    message = expect_message(2, Pose(0.123, -1.456, 3.0))
    assert heard_expect(message) == (2, 0.12, -1.46, 3.0)


@pytest.mark.parametrize("payload", [
    {"token": 1}, "EXPECT", None, {EXPECT: [2, 0.1]}, {EXPECT: 7}, {EXPECT: [2, "left", 0.0, 0.0]},
    {EXPECT: [2, None, 0.0, 0.0]},
])
def test_any_other_or_malformed_payload_is_not_an_expected_pass(payload):
    assert heard_expect(payload) is None  # never an exception in the receiver's frame
