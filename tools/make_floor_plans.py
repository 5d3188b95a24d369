#!/usr/bin/env python3
"""Draws the shipped floor plans: scenarios/office.png, small.png, small_narrow.png,
small_clutter.png, two_buildings.png and apartment.png.

8-bit grey PNGs written with zlib (Python 3 standard library only): 0 is wall, 255 free.
Coordinates below are metres from the image's bottom-left corner, as in the scenarios.

    python3 tools/make_floor_plans.py [--out-dir scenarios]
"""

import argparse
import os
import struct
import zlib

RESOLUTION = 0.05  # m per pixel
WALL, FREE = 0, 255


class Plan:
    def __init__(self, width_m, height_m):
        self.w = round(width_m / RESOLUTION)
        self.h = round(height_m / RESOLUTION)
        self.rows = [bytearray([FREE]) * self.w for _ in range(self.h)]  # row 0 = bottom

    def px(self, metres):
        return round(metres / RESOLUTION)

    def rect(self, x0, y0, x1, y1, value=WALL):
        """Fills [x0, x1) x [y0, y1) in metres."""
        self.rect_px(self.px(x0), self.px(y0), self.px(x1), self.px(y1), value)

    def rect_px(self, c0, r0, c1, r1, value=WALL):
        for r in range(max(r0, 0), min(r1, self.h)):
            row = self.rows[r]
            for c in range(max(c0, 0), min(c1, self.w)):
                row[c] = value

    def hwall(self, y, x0, x1, thick=0.1, doors=()):
        """A horizontal wall centred on y from x0 to x1, with (x_start, width) doors."""
        self.rect(x0, y - thick / 2, x1, y + thick / 2)
        for start, width in doors:
            self.rect(start, y - thick / 2 - 0.01, start + width, y + thick / 2 + 0.01, FREE)

    def vwall(self, x, y0, y1, thick=0.1, doors=()):
        self.rect(x - thick / 2, y0, x + thick / 2, y1)
        for start, width in doors:
            self.rect(x - thick / 2 - 0.01, start, x + thick / 2 + 0.01, start + width, FREE)

    def outer_wall(self, thick=0.15):
        self.rect(0, 0, self.w * RESOLUTION, thick)
        self.rect(0, self.h * RESOLUTION - thick, self.w * RESOLUTION, self.h * RESOLUTION)
        self.rect(0, 0, thick, self.h * RESOLUTION)
        self.rect(self.w * RESOLUTION - thick, 0, self.w * RESOLUTION, self.h * RESOLUTION)

    def is_free(self, x, y):
        return self.rows[self.px(y)][self.px(x)] == FREE

    def write_png(self, path):
        raw = b"".join(b"\x00" + bytes(self.rows[r]) for r in range(self.h - 1, -1, -1))

        def chunk(kind, data):
            body = kind + data
            return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

        png = b"\x89PNG\r\n\x1a\n"
        png += chunk(b"IHDR", struct.pack(">IIBBBBB", self.w, self.h, 8, 0, 0, 0, 0))
        png += chunk(b"IDAT", zlib.compress(raw, 9))
        png += chunk(b"IEND", b"")
        with open(path, "wb") as f:
            f.write(png)


def office():
    """20 m x 15 m: a corridor along y = 6..8 with offices below and open space above."""
    p = Plan(20.0, 15.0)
    p.outer_wall(0.15)
    # Corridor walls, with one door per room (>= 0.9 m).
    p.hwall(6.0, 0.0, 20.0, 0.15, doors=[(3.6, 1.0), (7.0, 1.0), (11.4, 1.0), (16.5, 1.1)])
    p.hwall(8.0, 0.0, 20.0, 0.15, doors=[(1.2, 1.2), (9.6, 1.0), (13.9, 1.0), (18.2, 1.2)])
    # Offices below the corridor, with doors between neighbours too (loops to explore).
    p.vwall(5.0, 0.0, 6.0, 0.1, doors=[(1.0, 1.0)])
    p.vwall(10.0, 0.0, 6.0, 0.15)
    p.vwall(14.5, 0.0, 6.0, 0.1, doors=[(3.8, 0.95)])
    # Start room furniture: a desk against the bottom wall and a cabinet, clear of the starts.
    p.rect(0.15, 0.15, 2.2, 0.8)
    p.rect(4.2, 2.8, 4.95, 4.6)
    # Office 2: a meeting table.
    p.rect(6.5, 2.0, 8.5, 3.2)
    # Office 3: an L-shaped partition and a pillar.
    p.vwall(12.2, 1.5, 4.5, 0.1)
    p.hwall(1.5, 12.2, 13.6, 0.1)
    p.rect(10.9, 4.6, 11.3, 5.0)
    # Office 4 (x 14.5..20): a store room in the corner, reached through a door.
    p.hwall(2.6, 17.0, 20.0, 0.1, doors=[(18.0, 1.0)])
    p.vwall(17.0, 0.0, 2.6, 0.1)
    # Corridor: two pillars.
    p.rect(6.0, 6.8, 6.3, 7.1)
    p.rect(15.0, 6.8, 15.3, 7.1)
    # Above the corridor: open-plan area (x < 8), a meeting room, a kitchen (x > 13).
    p.vwall(8.0, 8.0, 15.0, 0.15, doors=[(12.0, 1.0)])
    p.vwall(13.0, 8.0, 15.0, 0.15, doors=[(10.5, 1.0)])
    # Open plan: desk islands and pillars.
    for x0 in (1.2, 4.2):
        for y0 in (9.5, 12.4):
            p.rect(x0, y0, x0 + 2.0, y0 + 0.8)
    p.rect(3.6, 11.2, 3.9, 11.5)
    # A one-pixel glass partition in the open-plan area (1 px = 5 cm thick).
    c = p.px(6.9)
    p.rect_px(c, p.px(9.0), c + 1, p.px(13.8))
    # Meeting room: a long table, and a one-pixel partition ending in a diagonal corner.
    p.rect(9.2, 10.6, 11.8, 11.6)
    r = p.px(13.5)
    p.rect_px(p.px(9.0), r, p.px(10.5), r + 1)
    p.rect_px(p.px(10.5), r + 1, p.px(10.5) + 1, r + 2)  # touches the partition at a corner
    # Kitchen: counters along the top wall, an island, a fridge.
    p.rect(13.1, 14.2, 19.85, 14.85)
    p.rect(15.0, 10.5, 17.5, 11.5)
    p.rect(19.1, 12.2, 19.85, 13.1)
    for x, y in ((2.0, 3.0), (2.5, 3.0)):
        assert all(p.is_free(x + dx * 0.05, y + dy * 0.05)
                   for dx in range(-6, 7) for dy in range(-6, 7)), (x, y)
    return p


def small():
    """8 m x 6 m: three rooms joined by doors."""
    p = Plan(8.0, 6.0)
    p.outer_wall(0.15)
    p.vwall(4.5, 0.0, 6.0, 0.1, doors=[(1.6, 1.0), (4.3, 1.0)])
    p.hwall(3.5, 0.0, 4.5, 0.1, doors=[(2.8, 1.0)])
    p.rect(6.2, 2.5, 6.8, 3.1)    # a box in the right room
    p.rect(0.15, 5.2, 1.5, 5.85)  # a shelf in the top-left room
    for x, y in ((1.0, 1.0), (1.5, 1.0), (2.0, 1.0)):
        assert all(p.is_free(x + dx * 0.05, y + dy * 0.05)
                   for dx in range(-5, 6) for dy in range(-5, 6)), (x, y)
    return p


def small_narrow():
    """The small flat with a closet in the right room's top corner whose only opening is a
    0.2 m slot: the laser sees into it, no robot (0.354 m across) fits through."""
    p = small()
    p.vwall(6.6, 4.4, 6.0, 0.1)
    p.hwall(4.4, 6.6, 8.0, 0.1, doors=[(7.2, 0.2)])
    return p


def small_clutter():
    """The small flat with Jade's start (0.98, 1.0) boxed in on three sides: a desk 4 cm
    ahead and boxes 2 cm to either side, so that the only way out is backwards down a 0.4 m
    pocket, inside the planner's lethal band all the way; chairs are strewn around the room."""
    p = small()
    p.rect(1.2, 0.55, 1.6, 1.45)   # the desk ahead
    p.rect(0.7, 1.2, 1.2, 1.55)    # a box on the left
    p.rect(0.7, 0.15, 1.2, 0.8)    # a box on the right, against the bottom wall
    for x0, y0 in ((2.0, 1.8), (0.4, 2.4), (2.9, 0.5), (1.6, 2.8), (3.5, 2.2)):
        p.rect(x0, y0, x0 + 0.4, y0 + 0.4)  # chairs
    return p


def two_buildings():
    """Two separate 5 m x 4 m buildings, 1 m apart: their maps must never be merged."""
    p = Plan(11.0, 4.0)
    p.rect(5.0, 0.0, 6.0, 4.0)  # the solid ground between them
    for x0 in (0.0, 6.0):
        p.rect(x0, 0.0, x0 + 5.0, 0.15)
        p.rect(x0, 3.85, x0 + 5.0, 4.0)
        p.rect(x0, 0.0, x0 + 0.15, 4.0)
        p.rect(x0 + 4.85, 0.0, x0 + 5.0, 4.0)
    # Different insides, so that no merger could mistake one for the other.
    p.vwall(2.5, 0.0, 4.0, 0.1, doors=[(1.5, 1.0)])
    p.rect(3.6, 2.6, 4.2, 3.2)
    p.hwall(2.0, 6.0, 11.0, 0.1, doors=[(7.0, 1.0), (9.2, 0.9)])
    p.rect(6.15, 3.2, 7.0, 3.85)
    for x, y in ((1.0, 1.0), (7.5, 1.0)):
        assert all(p.is_free(x + dx * 0.05, y + dy * 0.05)
                   for dx in range(-5, 6) for dy in range(-5, 6)), (x, y)
    return p


def apartment():
    """12 m x 9 m, the paper's second test (Table 6, Fig. 11): an entrance corridor, two
    bedrooms, a bathroom, a living room and a kitchen. A = (1.0, 4.7) in the corridor by the
    entrance, B = (9.0, 6.5) in the kitchen."""
    p = Plan(12.0, 9.0)
    p.outer_wall(0.15)
    # The corridor, y 4.0..5.4 from the entrance (x = 0) to bedroom 2's door (x = 8).
    p.hwall(4.0, 0.0, 8.0, 0.1, doors=[(1.6, 0.9), (5.2, 0.8)])
    p.hwall(5.4, 0.0, 8.0, 0.1, doors=[(2.2, 1.6), (6.2, 0.9)])
    p.vwall(4.6, 0.0, 4.0, 0.1)  # bedroom 1 | bathroom
    p.vwall(8.0, 0.0, 9.0, 0.15, doors=[(4.35, 0.9), (6.4, 1.3)])  # bedroom 2, kitchen
    p.hwall(5.4, 8.0, 12.0, 0.1)  # bedroom 2 | kitchen
    # Bedroom 1: a bed and a wardrobe.
    p.rect(0.15, 0.15, 2.0, 2.2)
    p.rect(3.8, 0.15, 4.55, 1.6)
    # Bathroom: a tub and a basin.
    p.rect(6.9, 0.15, 7.95, 1.9)
    p.rect(4.65, 3.2, 5.2, 3.95)
    # Living room: a sofa, a low table, a TV unit and a pillar.
    p.rect(0.5, 8.1, 3.2, 8.85)
    p.rect(1.2, 6.6, 2.6, 7.3)
    p.rect(5.0, 8.45, 7.0, 8.85)
    p.rect(4.3, 6.2, 4.6, 6.5)
    # Kitchen: counters along the top and right walls, an island.
    p.rect(8.1, 8.3, 11.85, 8.85)
    p.rect(11.3, 5.5, 11.85, 8.3)
    p.rect(9.6, 6.9, 10.6, 7.5)
    # Bedroom 2: a bed, a desk.
    p.rect(10.0, 0.6, 11.85, 2.6)
    p.rect(8.1, 0.15, 9.4, 0.7)
    for x, y in ((1.0, 4.7), (1.5, 4.7), (9.0, 6.5)):
        assert all(p.is_free(x + dx * 0.05, y + dy * 0.05)
                   for dx in range(-5, 6) for dy in range(-5, 6)), (x, y)
    return p


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser.add_argument("--out-dir", default=os.path.join(root, "scenarios"))
    args = parser.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)
    office().write_png(os.path.join(args.out_dir, "office.png"))
    small().write_png(os.path.join(args.out_dir, "small.png"))
    small_narrow().write_png(os.path.join(args.out_dir, "small_narrow.png"))
    small_clutter().write_png(os.path.join(args.out_dir, "small_clutter.png"))
    two_buildings().write_png(os.path.join(args.out_dir, "two_buildings.png"))
    apartment().write_png(os.path.join(args.out_dir, "apartment.png"))


if __name__ == "__main__":
    main()
