"""Named regions with a mode (the paper's Annotated Maps): polygons in the map frame."""


def inside(polygon, x, y):
    """Even-odd rule point-in-polygon test; polygon is a list of (x, y)."""
    hit = False
    n = len(polygon)
    for i in range(n):
        (ax, ay), (bx, by) = polygon[i], polygon[(i + 1) % n]
        if (ay > y) != (by > y) and x < ax + (y - ay) * (bx - ax) / (by - ay):
            hit = not hit
    return hit


def region_at(regions, x, y):
    """The first region (dict with name, mode, polygon) containing (x, y), or None."""
    for r in regions:
        if inside(r['polygon'], x, y):
            return r
    return None


def parse_regions(raw, param='~regions'):
    """Validate [{name, mode, polygon: [[x, y], ...]}]; ValueError names the bad entry."""
    if not isinstance(raw, list):
        raise ValueError('%s: must be a list of {name, mode, polygon}' % param)
    out = []
    for i, r in enumerate(raw):
        key = '%s[%d]' % (param, i)
        if not isinstance(r, dict) or not {'name', 'mode', 'polygon'} <= set(r):
            raise ValueError('%s: needs name, mode and polygon' % key)
        poly = r['polygon']
        if not isinstance(poly, list) or len(poly) < 3 or not all(
                isinstance(p, (list, tuple)) and len(p) == 2 and all(isinstance(c, (int, float)) for c in p) for p in poly):
            raise ValueError('%s/polygon: must be at least 3 [x, y] points' % key)
        out.append({'name': str(r['name']), 'mode': str(r['mode']), 'polygon': [(float(a), float(b)) for a, b in poly]})
    return out
