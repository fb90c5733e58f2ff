"""The radio delivers with the configured delay, loses the configured share, refuses big payloads."""

import pytest

from sim.radio import Radio, RadioConfig, RadioError


def _team_radio(config, seed=0):
    radio = Radio(config, seed=seed)
    for n in (1, 2, 3):
        radio.join(n, 0)
    radio.join(9, 1)
    return radio


def test_delay_is_exact_without_jitter_and_only_teammates_receive():
    radio = _team_radio(RadioConfig(delay=3, jitter=0, loss=0.0))
    radio.send(1, {"hi": 1}, frame=10)
    assert radio.receive(2, 12) == ()
    got = radio.receive(2, 13)
    assert [(m.sender, m.payload, m.sent_frame) for m in got] == [(1, {"hi": 1}, 10)]
    assert radio.receive(2, 14) == () and radio.receive(1, 13) == () and radio.receive(9, 13) == ()
    assert len(radio.receive(3, 20)) == 1


def test_jitter_stays_within_bounds():
    radio = _team_radio(RadioConfig(delay=2, jitter=2, loss=0.0))
    arrivals = []
    for f in range(200):
        radio.send(1, f, frame=f)
    for f in range(205):
        for m in radio.receive(2, f):
            arrivals.append(f - m.payload)
    assert len(arrivals) == 200 and set(arrivals) <= {2, 3, 4} and len(set(arrivals)) == 3


@pytest.mark.parametrize("loss", [0.0, 0.25, 0.6])
def test_loss_rate_matches_the_configuration(loss):
    radio = _team_radio(RadioConfig(delay=0, jitter=0, loss=loss), seed=5)
    n = 4000
    for f in range(n):
        radio.send(1, 0, frame=f)
    received = sum(len(radio.receive(2, f)) for f in range(n))
    rate = 1 - received / n
    print(f"configured loss {loss:.2f}, measured {rate:.3f} over {n} messages")
    assert abs(rate - loss) < 0.03


def test_payload_limit_and_bad_config():
    radio = _team_radio(RadioConfig(payload_limit=10))
    with pytest.raises(RadioError, match="over the 10-byte payload limit"):
        radio.send(1, "x" * 20, frame=1)
    with pytest.raises(RadioError, match="has not joined"):
        radio.send(7, 0, frame=1)
    with pytest.raises(ValueError, match="loss"):
        RadioConfig(loss=1.5)
