"""Encode and decode frames by message name (ulc/dbw's codec)."""

from ulc import _ulc


def encode(name, fields=None, *, saturate=False, **kwargs):
    """The payload (bytes) of message `name` ("UlcCmd", "SteeringCmd", ... see message_names()).

    Fields come as a dict and/or keyword arguments, named as message_fields(name) lists them;
    the rest default to 0 / False. A NaN, an undefined enum value, or, unless saturate=True, a
    value outside its field's range raises ValueError naming the field, the value and the range;
    an unknown field raises KeyError. With saturate=True out-of-range values are saturated to
    the range, as the C++ codec does.
    """
    merged = dict(fields or {})
    merged.update(kwargs)
    return _ulc.encode(name, merged, saturate)


def decode(name, data):
    """The fields of message `name` (a dict) decoded from its payload `data` (bytes).

    ValueError names the reason (short length, undefined value, reserved bits ...) and the field
    when the codec rejects the frame; nothing is half-decoded.
    """
    return _ulc.decode(name, bytes(data))
