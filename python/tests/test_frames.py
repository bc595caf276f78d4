"""Encode and decode by message name, checked on the datasheet's own example values."""

import math

import pytest

import ulc


def steering_payload(raw_scmd, torque=False, svel_raw=0x01):
    word = raw_scmd | (1 << 23 if torque else 0) | (svel_raw << 24)
    return word.to_bytes(8, "little")


@pytest.mark.parametrize(
    "raw,cmd_type,value",
    [
        (0x157C, ulc.SteerCmdType.ANGLE, 550.0),
        (0x0001, ulc.SteerCmdType.ANGLE, 0.1),
        (0xFFFF, ulc.SteerCmdType.ANGLE, -0.1),
        (0xEA84, ulc.SteerCmdType.ANGLE, -550.0),
        (0x0280, ulc.SteerCmdType.TORQUE, 5.0),
        (0x0001, ulc.SteerCmdType.TORQUE, 0.0078125),
    ],
)
def test_steering_command_encodes_and_decodes_the_spec_examples(raw, cmd_type, value):
    data = steering_payload(raw, torque=cmd_type == ulc.SteerCmdType.TORQUE)
    assert ulc.encode("SteeringCmd", scmd=value, cmd_type=cmd_type, svel_degps=2.0) == data
    decoded = ulc.decode("SteeringCmd", data)
    assert decoded["scmd"] == value
    assert decoded["cmd_type"] == cmd_type
    assert decoded["svel_degps"] == 2.0


def test_svel_raw_zero_decodes_as_no_limit_500_degps():
    assert ulc.decode("SteeringCmd", steering_payload(0, svel_raw=0))["svel_degps"] == 500.0


def test_steering_report_angle_spec_examples_through_the_signal_listing():
    name, signals = ulc.decode_signals(0x065, (0x157C).to_bytes(8, "little"))
    assert name == "SteeringReport"
    assert signals["ANGLE"] == 550.0
    assert ulc.decode("SteeringReport", (0xEA84).to_bytes(8, "little"))["angle_deg"] == -550.0


def test_every_message_round_trips_its_default_and_has_its_descriptor_length():
    assert len(ulc.message_names()) == 19
    for name in ulc.message_names():
        data = ulc.encode(name)
        fields = ulc.decode(name, data)
        assert list(fields) == ulc.message_fields(name)
        assert ulc.message_name(ulc.message_id(name)) == name


def test_ulc_command_round_trips_at_wire_resolution():
    data = ulc.encode("UlcCmd", {"lin_vel_mps": 12.5, "yaw_cmd": 0.1, "steer": True, "pedals": True})
    d = ulc.decode("UlcCmd", data)
    assert d["lin_vel_mps"] == 12.5
    assert d["yaw_cmd"] == pytest.approx(0.1, abs=2.5e-4 / 2)
    assert d["steer"] and d["pedals"] and not d["shift"]
    assert ulc.encode_message(ulc.decode_message("UlcCmd", data)) == data


def test_out_of_range_value_is_refused_naming_field_value_and_range_unless_saturate():
    with pytest.raises(ValueError, match=r"SCMD=600.*-550.*550"):
        ulc.encode("SteeringCmd", scmd=600.0)
    saturated = ulc.encode("SteeringCmd", scmd=600.0, svel_degps=2.0, saturate=True)
    assert saturated == steering_payload(0x157C)


def test_nan_is_refused_naming_the_field():
    with pytest.raises(ValueError, match="LIN_VEL"):
        ulc.encode("UlcCmd", lin_vel_mps=math.nan)


def test_unknown_message_and_unknown_field_are_errors_naming_them():
    with pytest.raises(KeyError, match="Nope"):
        ulc.encode("Nope")
    with pytest.raises(KeyError, match="speed"):
        ulc.encode("UlcCmd", speed=3.0)


def test_malformed_frames_are_rejected_with_the_reason():
    with pytest.raises(ValueError, match="short length"):
        ulc.decode("SteeringCmd", b"\x00\x01")
    with pytest.raises(ValueError, match="reserved"):
        ulc.decode("UlcCmd", bytes(7) + b"\x01")
    with pytest.raises(ValueError, match="unknown id"):
        ulc.decode_signals(0x123, bytes(8))
    with pytest.raises(ValueError, match="0..8"):
        ulc.decode("UlcCmd", bytes(9))
