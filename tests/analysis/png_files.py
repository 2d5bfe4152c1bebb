"""What a written PNG file says about itself (its resolution)."""


def png_dpi(path):
    """Dots per inch of a PNG, from its pHYs chunk (pixels per metre)."""
    import struct
    data = path.read_bytes()
    at = data.find(b"pHYs")
    assert at > 0, f"{path} has no resolution"
    per_metre, _, unit = struct.unpack(">IIB", data[at + 4:at + 13])
    assert unit == 1
    return per_metre * 0.0254
