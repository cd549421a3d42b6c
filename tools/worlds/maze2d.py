#!/usr/bin/env python3
"""Writes worlds/maze2d.xml from the corridor plan below (python3, standard library only).

    python3 tools/worlds/maze2d.py > worlds/maze2d.xml      # prints the cell map on stderr

The maze is a 50 x 50 grid of 1 m cells; a free cell's centre (k + 0.5) is a lattice point of
the robot. Everything not carved free is a 1 m block, merged into as few boxes as a greedy scan
finds. The plan is one half of the maze; the other half is its mirror image about y = 25, so the
two spawns look alike and the agent must localise before it knows which way to turn.

Why corridors three cells wide: under 20 % slip a blind robot's position spreads by about
0.45 m per square-root step, so in a 12 m hall it is lost within about 60 steps and only a
landmark helps. In a three-cell corridor the walls absorb sideways slips, and the spread that is
left runs along the corridor, where landmarks at the corners and in alcoves pin it down.
"""
import sys

N = 50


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
SPAWNS = [(2, 46), (2, N - 1 - 46)]
GOAL = (45, 45, 24, 25)

HEADER = """<!-- Maze2D (SCENARIOS.md), written by tools/worlds/maze2d.py: edit the script, not this file.
     A 50 x 50 m maze of corridors three cells wide on a 1 m lattice: lattice points (spawn + whole
     steps) are cell centres (k + 0.5), walls are 1 m blocks on whole metres, so the 0.25 m robot box
     has 0.25 m clearance in a free cell and a move into a block is blocked. The lower half mirrors
     the upper one, and the initial belief is split over the two spawns, so the agent cannot tell
     north from south until a landmark reads its position. The shortest danger-free route from
     either spawn is 140 moves (the tests check at least 100). Each half has five landmarks:
     two on the route's corners and three in alcoves one or two steps off it; two danger zones
     (terminal, -800) per half close a dead end beyond a turn and one lane of a corridor. -->
<mujoco model="maze2d">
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
    <!-- the reference planner (RRT-Connect) in these corridors: 4 m edges that extend up to a wall
         and 30000 iterations; `ropras3 world reference worlds/maze2d.xml` measures 0.8 % failed
         queries with them and 56 % with the defaults (sim/episode.cc explains the entries) -->
    <numeric name="rrt_range" data="4"/>
    <numeric name="rrt_extend" data="1"/>
    <numeric name="rrt_max_iterations" data="30000"/>
  </custom>
  <include file="../models/robot2d.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="25 25 40" dir="-0.3 -0.2 -1" diffuse="0.55 0.55 0.55" castshadow="true"/>
    <light name="fill" directional="true" pos="25 25 40" dir="0.3 0.4 -1" diffuse="0.2 0.2 0.2" castshadow="false"/>
    <geom name="floor" type="plane" pos="25 25 0" size="25 25 0.1" material="floor"/>
    <geom name="wall0" type="box" pos="25 0 0.5" size="25.1 0.1 0.5" material="obstacle"/>
    <geom name="wall1" type="box" pos="25 50 0.5" size="25.1 0.1 0.5" material="obstacle"/>
    <geom name="wall2" type="box" pos="0 25 0.5" size="0.1 25.1 0.5" material="obstacle"/>
    <geom name="wall3" type="box" pos="50 25 0.5" size="0.1 25.1 0.5" material="obstacle"/>
"""


def both_halves(rects):
    return [r for u in rects for r in (u, mirror(u))]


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


def main():
    free = [[False] * N for _ in range(N)]
    for r in both_halves(UPPER_FREE) + SHARED_FREE:
        for x in range(r[0], r[1] + 1):
            for y in range(r[2], r[3] + 1):
                free[x][y] = True
    landmarks = both_halves(UPPER_LANDMARKS)
    dangers = both_halves(UPPER_DANGERS)
    out = [HEADER]
    for k, b in enumerate(solid_boxes(free)):
        out.append(f'    <geom name="block{k}" type="box" {box_attrs(b)} material="obstacle"/>\n')
    for k, r in enumerate(landmarks):
        out.append(f'    <site name="landmark{k}" type="box" {box_attrs(r)} rgba="0.85 0.2 0.85 0.55"/>\n')
    for k, r in enumerate(dangers):
        out.append(f'    <site name="danger{k}" type="box" {box_attrs(r)} rgba="0.9 0.22 0.22 0.55"/>\n')
    for k, (x, y) in enumerate(SPAWNS):
        out.append(f'    <site name="spawn{k}" type="sphere" pos="{x + 0.5:g} {y + 0.5:g} 0.5" size="0.35" rgba="1 0.6 0.2 0.6"/>\n')
    out.append(f'    <site name="goal0" type="box" {box_attrs(GOAL)} rgba="0.15 0.85 0.2 0.75"/>\n')
    sx, sy = SPAWNS[0][0] + 0.5, SPAWNS[0][1] + 0.5
    out.append(f'  </worldbody>\n  <keyframe>\n    <key name="home" qpos="{sx:g} {sy:g}" ctrl="{sx:g} {sy:g}"/>\n'
               '  </keyframe>\n</mujoco>\n')
    sys.stdout.write(''.join(out))
    # The cell map, top row first: # block, . free, L landmark, D danger, G goal, S spawn.
    for y in range(N - 1, -1, -1):
        row = ''
        for x in range(N):
            c = '.' if free[x][y] else '#'
            if any(inside(r, x, y) for r in landmarks):
                c = 'L'
            if any(inside(r, x, y) for r in dangers):
                c = 'D'
            if inside(GOAL, x, y):
                c = 'G'
            if (x, y) in SPAWNS:
                c = 'S'
            row += c
        print(row, file=sys.stderr)


if __name__ == '__main__':
    main()
