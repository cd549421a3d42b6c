#!/usr/bin/env python3
"""Writes the Maze2D worlds (python3, standard library only).

    python3 tools/worlds/maze2d.py > worlds/maze2d.xml                  # the paper's Figure 1(b)
    python3 tools/worlds/maze2d.py --layout corridors > worlds/maze2d_corridors.xml
    python3 tools/worlds/maze2d.py --as-drawn > /tmp/maze2d_as_drawn.xml  # Figure 1(b) without
                                                                         # our closures (below)

Each prints its cell map and the shortest danger-free route (in moves) from each spawn to the
goal and to every landmark on stderr. Both mazes are 50 x 50 grids of 1 m cells; a free cell's
centre (k + 0.5) is a lattice point of the robot (step 1), everything blocked is a 1 m block,
merged into as few boxes as a greedy scan finds, so the 0.25 m robot box keeps 0.25 m clearance.

Layout "figure1b" (worlds/maze2d.xml): the paper's Figure 1(b), a perspective view from above
the room's centre (the axes at the origin mark it). How the figure was read: the floor spans
pixels 30-392 (x) and 31-395 (y) of the 422 x 424 px panel, about 7.25 px per metre. Tops of
walls and the floor have the same shade, so a wall shows only by its side faces towards the
camera; the edge where such a face meets the floor is at floor level and gives the wall's face
to a fraction of a metre (faces' tops are displaced outwards by 9.4 % of their distance from the
point below the camera, (211, 226) px). A wall's far side is hidden: its thickness comes from
where its top hides the floor grid (the central room's east wall and the wall south of it are
3-4 m thick), from an end face seen edge-on (the wall north of the goal corridor is 2 m, the
south-west stub 1.6 m), or from where its top hides the outer wall's face (the three walls off
the north wall are 3 m); walls with no such clue are 1-2 m. Translucent boxes (landmarks,
dangers) were read from the corner nearest the centre, where their base shows.

As drawn, the shortest danger-free route from the spawns is 67 (north spawn) and 61 (south
spawn) moves, short of the paper's "a minimum of 100 primitive actions": the corridor east of
the central room is a hub a few steps from the goal corridor. To reach at least 100 we made five
changes (CHANGES below), each a few metres of wall, the fewest we found: a search over every set
of up to five of the figure's passages to close (and two candidate doors to open) found no set of
four that reaches 100 from both spawns with every landmark reachable. The north hall no longer
opens to the west corridor, the lane between the two long danger strips ends at the central
room's east wall, the hub no longer opens east into the north-east hall, and the goal corridor is
entered from that hall through a door by its west-end landmark instead of from the hub. The route
is now west corridor -> south corridor -> hub -> north hall -> north-east hall -> goal corridor ->
goal room: 123 moves from the north spawn, 105 from the south. Other choices: lattice cells
rounded to whole metres; the goal a sphere holding two lattice points, inside the goal room's
landmark; the spawns at the figure's orange circles, (1.5, 37.5) and (1.5, 13.5), on one lattice.

Why localising pays: east of the north spawn is the lane between the two long danger strips
(a dead end, where a 20 % slip is likely fatal), east of the south spawn is the route. The
belief starts split over the two spawns, so the agent must read a landmark (the west corridor's,
four moves south of the south spawn) before it knows which way to go.

Layout "corridors" (worlds/maze2d_corridors.xml, the project's earlier maze): corridors three
cells wide carved out of solid rock, mirrored about y = 25, so the two spawns look alike. Under
20 % slip a blind robot's position spreads by about 0.45 m per square-root step; in a three-cell
corridor the walls absorb sideways slips, and landmarks at the corners and in alcoves pin down
the spread along it.
"""
import argparse
import sys
from collections import deque

N = 50

# ---- Layout "corridors" ---------------------------------------------------------------------


def mirror(r):
    """The mirror image of the cell rectangle (x0, x1, y0, y1) about y = 25."""
    x0, x1, y0, y1 = r
    return (x0, x1, N - 1 - y1, N - 1 - y0)


# Free cell rectangles (x0, x1, y0, y1), inclusive, in the upper half. The route from the spawn:
# east along L1, down D1, west along L2, down D2, east along L3, down D3 into the goal room.
UPPER_FREE = [
    (1, 4, 45, 48),    # spawn room
    (1, 47, 45, 47),   # L1, eastwards
    (45, 47, 39, 47),  # D1
    (1, 47, 39, 41),   # L2, westwards; x 1-4 is a dead end beyond the turn into D2
    (5, 7, 33, 41),    # D2
    (5, 47, 33, 35),   # L3, eastwards
    (45, 47, 26, 35),  # D3, down to the goal room
    (10, 11, 48, 48),  # alcove above L1
    (24, 25, 42, 43),  # alcove above L2
    (24, 25, 31, 32),  # alcove below L3
]
SHARED_FREE = [(42, 48, 22, 27)]  # the goal room between the halves

UPPER_LANDMARKS = [
    (10, 11, 48, 48),  # alcove above L1, a step off the route near the spawn
    (45, 47, 45, 47),  # the L1/D1 corner
    (24, 25, 42, 43),  # alcove above L2, two steps off the route
    (5, 7, 39, 41),    # the L2/D2 corner
    (24, 25, 31, 32),  # alcove below L3, two steps off the route
]
UPPER_DANGERS = [
    (1, 2, 39, 41),    # the dead end beyond the L2/D2 turn: overshooting the turn is fatal
    (22, 27, 35, 35),  # L3's lane beside its alcove wall: the corridor is two cells wide there
]

# ---- Layout "figure1b" ----------------------------------------------------------------------
# Cell rectangles (x0, x1, y0, y1), inclusive; cell (x, y) is [x, x+1) x [y, y+1). The metres
# in the comments are the figure's, as measured (see the docstring).

FIGURE_WALLS = [
    (4, 6, 45, 49),    # off the north wall, face x 6.8, y 45.2-50; 3 m thick (hides the wall's face)
    (22, 24, 45, 49),  # off the north wall, x 22-25, y 45.3-50
    (37, 39, 45, 49),  # off the north wall, face x 36.6, y 45.2-50
    (9, 9, 41, 44),    # stub on the north hall's wall, face x 10, y 41-45
    (3, 29, 40, 40),   # the north hall's south wall, face y 40.1, from x 3.3 ...
    (33, 36, 40, 40),  # ... with a door at x 30.3-33
    (33, 33, 41, 43),  # stub east of that door, face x 33, y 40.2-43.5
    (4, 6, 21, 35),    # the central room's west wall, face x 6.8, y 20.6-35.6
    (5, 29, 17, 20),   # the central room's south wall, face y 20.6; hides the grid to y 16.9
    (27, 29, 21, 35),  # its east wall, face x 26.6, y 20.6-36.2; hides the grid to x 29.9
    (3, 26, 10, 11),   # the south corridor's south wall, face y 12.2, x 3-27.3
    (3, 7, 3, 4),      # the south-west stub, y 3.4-5.3 (its east end face is seen), x 3.3-8.2 ...
    (3, 4, 5, 6),      # ... with a spur north, face x 4.8, y 5.3-7.2
    (10, 26, 3, 4),    # the bottom corridor's north wall, face y 5.3, x 10.3-26.8 ...
    (26, 26, 5, 7),    # ... with a spur north at its east end, x 26.5-27, y 5.3-8.3
    (37, 39, 32, 40),  # the north-east hall's west wall, face x 36.6, y 32-40.2, 3 m (end face)
    (37, 49, 27, 28),  # the goal corridor's north wall, face y 26.8, 2 m (its west end face)
    (37, 37, 0, 21),   # the goal room's west wall, face x 36.6, y 0-22.3
    (37, 44, 21, 21),  # the goal room's north wall, face y 22.3, to x 44.8 (the entrance) ...
    (48, 49, 19, 21),  # ... and the block east of the entrance, face x 48.3, y 18.5-22.3
]
# Our changes (see the docstring): (kind, rectangle, why). "close" adds wall, "open" removes it.
CHANGES = [
    ('close', (0, 2, 40, 40), 'the north hall no longer opens to the west corridor'),
    ('close', (27, 29, 36, 39), 'the lane between the danger strips ends at the central room'),
    ('close', (37, 39, 29, 31), 'the hub no longer opens east to the north-east hall'),
    ('close', (37, 37, 22, 26), 'the goal corridor no longer opens west to the hub'),
    ('open', (40, 41, 27, 28), 'a door from the north-east hall into the goal corridor'),
]
FIGURE_LANDMARKS = [
    (31, 33, 35, 37),  # the hub's north end, x 31.3-34, y 35-37.5
    (38, 40, 22, 24),  # the goal corridor's west end, x 36.8-40.2, y 22.3-24.6 (one east of
                       # the figure's, off the wall that closes the corridor's west end)
    (41, 44, 15, 17),  # around the goal, x 41.5-44.5, y 14.7-17.5
    (23, 25, 13, 15),  # the south corridor's east end, x 23.5-26, y 13-15.7
    (30, 32, 9, 11),   # the hub's south-west side, x 30-32.5, y 9-11.5
    (0, 1, 7, 9),      # the west corridor, at the west wall, y 7-9.6
    (2, 4, 0, 1),      # the bottom corridor's west end, x 2-5, y 0-2.5
    (29, 31, 0, 2),    # the bottom corridor's east end, x 29.5-32, y 0-2.8
]
FIGURE_DANGERS = [
    (11, 25, 38, 39),  # the long strip along the north hall's wall, x 10.8-26, y 38-40.3
    (11, 25, 34, 35),  # the long strip along the central room's north side, y 33.8-36.3
    (12, 23, 0, 1),    # the strip along the south wall, x 12.2-23.6, y 0-1.8
    (49, 49, 22, 26),  # the small one at the east wall, the goal corridor's east end
]
FIGURE_SPAWNS = [(1, 37), (1, 13)]  # orange circles at (1.0, 38.1) and (0.9, 13.6), radius 0.55;
FIGURE_SPAWN_RADIUS = 0.55           # the next lattice point is 1 away, so the belief starts at the centre
# The green sphere, centre (42.9, 16.5), radius about 1.1: a sphere of radius 1 at (43, 16.5) holds
# the lattice points (42.5, 16.5) and (43.5, 16.5), the next ones are 1.12 away.
FIGURE_GOAL = (42, 43, 16, 16)
FIGURE_GOAL_SITE = 'type="sphere" pos="43 16.5 0.5" size="1"'  # opaque, to show green inside the landmark
FIGURE_GOAL_RGBA = '0.15 0.85 0.2 1'

# ---- Writing --------------------------------------------------------------------------------

PREAMBLE = """<mujoco model="maze2d">
  <option timestep="0.002"/>
  <visual>
    <global offwidth="1920" offheight="1440"/>
    <quality shadowsize="4096" offsamples="8"/>
    <headlight ambient="0.35 0.35 0.38" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05"/>
    <map znear="0.01" zfar="400"/>
  </visual>
  <asset>
    <texture name="sky" type="skybox" builtin="flat" rgb1="0.69 0.69 0.8" rgb2="0.69 0.69 0.8" width="32" height="32"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.93 0.93 0.93" rgb2="0.9 0.9 0.9" mark="edge" markrgb="0.8 0.8 0.82" width="256" height="256"/>
    <material name="floor" texture="grid" texuniform="true" texrepeat="0.5 0.5" reflectance="0"/>
    <material name="obstacle" rgba="0.86 0.86 0.88 1" specular="0.1"/>
  </asset>
  <custom>
    <text name="scenario" data="navigation"/>
    <numeric name="bounds" data="0 0 0 50 50 1"/>
    <numeric name="step_size" data="1"/>
    <numeric name="slip_prob" data="0.2"/>
    <numeric name="obs_noise" data="0.1"/>
    <numeric name="step_reward" data="-0.1"/>
    <numeric name="goal_reward" data="800"/>
    <numeric name="danger_reward" data="-800"/>
    <numeric name="max_steps" data="800"/>
    <numeric name="discount" data="0.99"/>
"""
CORRIDOR_TUNING = """    <!-- the reference planner (RRT-Connect) in these corridors: 4 m edges that extend up to a wall
         and 30000 iterations; `ropras3 world reference worlds/maze2d_corridors.xml` measures 0.8 % failed
         queries with them and 56 % with the defaults (sim/episode.cc explains the entries) -->
    <numeric name="rrt_range" data="4"/>
    <numeric name="rrt_extend" data="1"/>
    <numeric name="rrt_max_iterations" data="30000"/>
"""
WORLDBODY = """  </custom>
  <include file="../models/robot2d.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="25 25 40" dir="-0.3 -0.2 -1" diffuse="0.55 0.55 0.55" castshadow="true"/>
    <light name="fill" directional="true" pos="25 25 40" dir="0.3 0.4 -1" diffuse="0.2 0.2 0.2" castshadow="false"/>
    <geom name="floor" type="plane" pos="25 25 0" size="25 25 0.1" material="floor"/>
"""
# The corridor maze's outer walls straddle the map's edge (its border cells are rock anyway);
# Figure 1(b)'s room is open up to the edge, so its walls stand just outside it, 1 m thick as in
# the figure, keeping the 0.25 m clearance for the border cells.
THIN_OUTER_WALLS = """    <geom name="wall0" type="box" pos="25 0 0.5" size="25.1 0.1 0.5" material="obstacle"/>
    <geom name="wall1" type="box" pos="25 50 0.5" size="25.1 0.1 0.5" material="obstacle"/>
    <geom name="wall2" type="box" pos="0 25 0.5" size="0.1 25.1 0.5" material="obstacle"/>
    <geom name="wall3" type="box" pos="50 25 0.5" size="0.1 25.1 0.5" material="obstacle"/>
"""
OUTSIDE_OUTER_WALLS = """    <geom name="wall0" type="box" pos="25 -0.5 0.5" size="26 0.5 0.5" material="obstacle"/>
    <geom name="wall1" type="box" pos="25 50.5 0.5" size="26 0.5 0.5" material="obstacle"/>
    <geom name="wall2" type="box" pos="-0.5 25 0.5" size="0.5 25 0.5" material="obstacle"/>
    <geom name="wall3" type="box" pos="50.5 25 0.5" size="0.5 25 0.5" material="obstacle"/>
"""

CORRIDORS_COMMENT = """<!-- Maze2D corridors (SCENARIOS.md), written by `tools/worlds/maze2d.py --layout corridors`: edit the
     script, not this file. The project's earlier maze, kept beside the paper's (maze2d.xml) for its
     regression gate. A 50 x 50 m maze of corridors three cells wide on a 1 m lattice: lattice points
     (spawn + whole steps) are cell centres (k + 0.5), walls are 1 m blocks on whole metres, so the
     0.25 m robot box has 0.25 m clearance in a free cell and a move into a block is blocked. The lower
     half mirrors the upper one, and the initial belief is split over the two spawns, so the agent
     cannot tell north from south until a landmark reads its position. The shortest danger-free route
     from either spawn is 140 moves (the tests check at least 100). Each half has five landmarks:
     two on the route's corners and three in alcoves one or two steps off it; two danger zones
     (terminal, -800) per half close a dead end beyond a turn and one lane of a corridor. -->
"""
FIGURE1B_COMMENT = """<!-- Maze2D (SCENARIOS.md) after the paper's Figure 1(b), written by tools/worlds/maze2d.py{flag}: edit the
     script, not this file (its docstring says how the figure was read and what we changed).
     A 50 x 50 m room divided by walls into halls and passages, on a 1 m lattice: lattice points
     (spawn + whole steps) are cell centres (k + 0.5), walls are 1 m blocks on whole metres, so the
     0.25 m robot box has 0.25 m clearance and a move into a block is blocked. Two spawns on the west
     side (the initial belief is split over them), eight landmarks, two long danger strips north-west
     of the centre, one along the south wall and a small one at the east wall, the goal in the
     enclosed room on the east. Shortest danger-free route: {moves} moves from spawn0, spawn1. -->
"""


def solid_boxes(free):
    """Greedy merge of the solid cells into rectangles: widest run first, then as tall as fits."""
    used = [[False] * N for _ in range(N)]
    boxes = []
    for y in range(N):
        for x in range(N):
            if free[x][y] or used[x][y]:
                continue
            x1 = x
            while x1 + 1 < N and not free[x1 + 1][y] and not used[x1 + 1][y]:
                x1 += 1
            y1 = y
            while y1 + 1 < N and all(not free[i][y1 + 1] and not used[i][y1 + 1]
                                     for i in range(x, x1 + 1)):
                y1 += 1
            for i in range(x, x1 + 1):
                for j in range(y, y1 + 1):
                    used[i][j] = True
            boxes.append((x, x1, y, y1))
    return boxes


def box_attrs(r):
    x0, x1, y0, y1 = r
    return f'pos="{(x0 + x1 + 1) / 2:g} {(y0 + y1 + 1) / 2:g} 0.5" size="{(x1 - x0 + 1) / 2:g} {(y1 - y0 + 1) / 2:g} 0.5"'


def inside(r, x, y):
    return r[0] <= x <= r[1] and r[2] <= y <= r[3]


def cells(r):
    return [(x, y) for x in range(r[0], r[1] + 1) for y in range(r[2], r[3] + 1)]


def corridors():
    def both(rects):
        return [r for u in rects for r in (u, mirror(u))]

    free = [[False] * N for _ in range(N)]
    for r in both(UPPER_FREE) + SHARED_FREE:
        for x, y in cells(r):
            free[x][y] = True
    return dict(free=free, landmarks=both(UPPER_LANDMARKS), dangers=both(UPPER_DANGERS),
                spawns=[(2, 46), (2, N - 1 - 46)], goal=(45, 45, 24, 25),
                goal_site=f'type="box" {box_attrs((45, 45, 24, 25))}', goal_rgba='0.15 0.85 0.2 0.75', spawn_radius=0.35)


def figure1b(as_drawn):
    free = [[True] * N for _ in range(N)]
    for r in FIGURE_WALLS:
        for x, y in cells(r):
            free[x][y] = False
    for kind, r, _ in ([] if as_drawn else CHANGES):
        for x, y in cells(r):
            free[x][y] = kind == 'open'
    return dict(free=free, landmarks=FIGURE_LANDMARKS, dangers=FIGURE_DANGERS,
                spawns=FIGURE_SPAWNS, goal=FIGURE_GOAL, goal_site=FIGURE_GOAL_SITE,
                goal_rgba=FIGURE_GOAL_RGBA, spawn_radius=FIGURE_SPAWN_RADIUS)


def moves_from(layout, start):
    """Breadth-first moves over free, danger-free cells from `start`."""
    free, dangers = layout['free'], layout['dangers']
    dist = {start: 0}
    queue = deque([start])
    while queue:
        x, y = queue.popleft()
        for nx, ny in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
            if (0 <= nx < N and 0 <= ny < N and free[nx][ny] and (nx, ny) not in dist
                    and not any(inside(d, nx, ny) for d in dangers)):
                dist[(nx, ny)] = dist[(x, y)] + 1
                queue.append((nx, ny))
    return dist


def nearest(dist, r):
    return min((dist[c] for c in cells(r) if c in dist), default=None)


def world_xml(layout, comment, tuning, outer_walls):
    out = [comment, PREAMBLE, tuning, WORLDBODY, outer_walls]
    for k, b in enumerate(solid_boxes(layout['free'])):
        out.append(f'    <geom name="block{k}" type="box" {box_attrs(b)} material="obstacle"/>\n')
    for k, r in enumerate(layout['landmarks']):
        out.append(f'    <site name="landmark{k}" type="box" {box_attrs(r)} rgba="0.85 0.2 0.85 0.55"/>\n')
    for k, r in enumerate(layout['dangers']):
        out.append(f'    <site name="danger{k}" type="box" {box_attrs(r)} rgba="0.9 0.22 0.22 0.55"/>\n')
    for k, (x, y) in enumerate(layout['spawns']):
        out.append(f'    <site name="spawn{k}" type="sphere" pos="{x + 0.5:g} {y + 0.5:g} 0.5" size="{layout["spawn_radius"]:g}" rgba="1 0.6 0.2 0.6"/>\n')
    out.append(f'    <site name="goal0" {layout["goal_site"]} rgba="{layout["goal_rgba"]}"/>\n')
    sx, sy = layout['spawns'][0][0] + 0.5, layout['spawns'][0][1] + 0.5
    out.append(f'  </worldbody>\n  <keyframe>\n    <key name="home" qpos="{sx:g} {sy:g}" ctrl="{sx:g} {sy:g}"/>\n'
               '  </keyframe>\n</mujoco>\n')
    return ''.join(out)


def report(layout, dists):
    """The cell map, top row first (# block, . free, L landmark, D danger, G goal, S spawn),
    then the moves from each spawn, on stderr."""
    for y in range(N - 1, -1, -1):
        row = ''
        for x in range(N):
            c = '.' if layout['free'][x][y] else '#'
            if any(inside(r, x, y) for r in layout['landmarks']):
                c = 'L'
            if any(inside(r, x, y) for r in layout['dangers']):
                c = 'D'
            if inside(layout['goal'], x, y):
                c = 'G'
            if (x, y) in layout['spawns']:
                c = 'S'
            row += c
        print(row, file=sys.stderr)
    for k, dist in enumerate(dists):
        marks = ' '.join(f'L{i}:{nearest(dist, r)}' for i, r in enumerate(layout['landmarks']))
        print(f'spawn{k}: goal {nearest(dist, layout["goal"])} moves; landmarks {marks}',
              file=sys.stderr)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--layout', choices=['figure1b', 'corridors'], default='figure1b')
    parser.add_argument('--as-drawn', action='store_true',
                        help='figure1b without our changes (shorter than 100 moves)')
    args = parser.parse_args()
    if args.layout == 'corridors':
        layout = corridors()
        dists = [moves_from(layout, s) for s in layout['spawns']]
        xml = world_xml(layout, CORRIDORS_COMMENT, CORRIDOR_TUNING, THIN_OUTER_WALLS)
    else:
        layout = figure1b(args.as_drawn)
        dists = [moves_from(layout, s) for s in layout['spawns']]
        moves = ', '.join(str(nearest(d, layout['goal'])) for d in dists)
        flag = ' --as-drawn' if args.as_drawn else ''
        xml = world_xml(layout, FIGURE1B_COMMENT.format(flag=flag, moves=moves), '',
                        OUTSIDE_OUTER_WALLS)
    sys.stdout.write(xml)
    report(layout, dists)


if __name__ == '__main__':
    main()
