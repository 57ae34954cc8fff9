// materials.inc: the brick room's procedural surfaces (brick walls, wooden floor, plaster
// ceiling) and the outside world's materials. Built-in patterns only: Debian's povray package
// ships no include files, so nothing here may #include colors.inc or functions.inc.
// Colours are given as srgb (assumed_gamma 1.0 in brick_room.pov).

// ---------------------------------------------------------------- bricks
// Course and stretcher sizes of a real wall: 215 x 65 mm bricks with 10 mm joints.
#declare BrickL = 0.225;          // brick + joint, along the wall
#declare BrickH = 0.075;          // brick + joint, one course
#declare Joint  = 0.010;

#declare F_cells   = function { pattern { cells } }                 // one random value per unit cell
#declare F_grain   = function { pattern { granite scale 0.35 } }     // fine speckle inside a brick
#declare F_blotch  = function { pattern { bozo scale 0.06 } }        // soft tone drift inside a brick

// Course index, and the along-wall coordinate in brick units with every other course offset
// by half a brick (running bond).
#declare F_course = function(v) { floor(v / BrickH) }
#declare F_bond   = function(u, v) { u / BrickL + 0.5 * abs(mod(F_course(v), 2)) }
#declare F_joint  = function(u, v) {
  max(v / BrickH - F_course(v) < Joint / BrickH,
      F_bond(u, v) - floor(F_bond(u, v)) < Joint / BrickL) }
// 0 .. 0.08: mortar; 0.12 .. 1: brick, its tone chosen per brick (cells at the brick's index,
// `w` separates the walls) plus a little speckle and drift inside each brick.
#declare F_brick_value = function(u, v, w, x0, y0, z0) {
  select(F_joint(u, v) - 0.5,
         min(1, max(0.12, 0.14 + 0.70 * F_cells(floor(F_bond(u, v)) + 0.5, F_course(v) + 0.5, w)
                          + 0.10 * F_grain(x0, y0, z0) + 0.08 * (F_blotch(x0, y0, z0) - 0.5))),
         0.08 * F_grain(x0, y0, z0)) }

#declare BrickColours = color_map {
  [0.00 srgb <0.58, 0.56, 0.52>]
  [0.08 srgb <0.70, 0.68, 0.63>]
  [0.12 srgb <0.36, 0.15, 0.10>]
  [0.40 srgb <0.50, 0.22, 0.14>]
  [0.70 srgb <0.60, 0.29, 0.17>]
  [0.90 srgb <0.66, 0.36, 0.22>]
  [1.00 srgb <0.52, 0.33, 0.25>]
}
#declare WallFinish = finish { ambient 0.10 diffuse 0.80 specular 0.02 roughness 0.1 }

// A wall in a plane of constant z (u = x) or of constant x (u = z); `Id` picks its bricks.
#macro BrickTextureZ(Id)
  texture {
    pigment { function { F_brick_value(x, y, Id, x, y, z) } color_map { BrickColours } }
    normal  { granite 0.06 scale 0.02 }
    finish  { WallFinish }
  }
#end
#macro BrickTextureX(Id)
  texture {
    pigment { function { F_brick_value(z, y, Id, x, y, z) } color_map { BrickColours } }
    normal  { granite 0.06 scale 0.02 }
    finish  { WallFinish }
  }
#end

// ---------------------------------------------------------------- floor boards
// Boards 0.14 m wide running along z, 1.2 m long, their ends staggered per row of boards.
#declare BoardW = 0.14;
#declare BoardL = 1.20;
#declare Gap    = 0.003;
#declare F_wood = function { pattern { wood turbulence <0.08, 0.08, 0.5> octaves 3 scale <0.035, 0.035, 1.5> } }
#declare F_streak = function { pattern { granite scale <0.004, 0.004, 0.30> } }
#declare F_board_row = function(u) { floor(u / BoardW) }
#declare F_board_along = function(u, s) { s / BoardL + F_cells(F_board_row(u) + 0.5, 0.5, 11.5) }
#declare F_board_gap = function(u, s) {
  max(u / BoardW - F_board_row(u) < Gap / BoardW,
      F_board_along(u, s) - floor(F_board_along(u, s)) < Gap / BoardL) }
#declare F_board_value = function(u, v, s) {
  select(F_board_gap(u, s) - 0.5,
         0.12 + 0.88 * (0.55 * F_cells(F_board_row(u) + 0.5, floor(F_board_along(u, s)) + 0.5, 21.5)
                        + 0.15 * F_streak(u, v, s)
                        + 0.30 * F_wood(u + 7.3 * F_cells(F_board_row(u) + 0.5, floor(F_board_along(u, s)) + 0.5, 31.5),
                                        v + 3.1 * F_cells(F_board_row(u) + 0.5, floor(F_board_along(u, s)) + 0.5, 41.5),
                                        s)),
         0.0) }
#declare FloorTexture = texture {
  pigment { function { F_board_value(x, y, z) }
    color_map {
      [0.00 srgb <0.10, 0.07, 0.05>]
      [0.10 srgb <0.12, 0.08, 0.05>]
      [0.12 srgb <0.42, 0.27, 0.15>]
      [0.50 srgb <0.56, 0.37, 0.21>]
      [0.80 srgb <0.64, 0.45, 0.27>]
      [1.00 srgb <0.50, 0.33, 0.19>]
    } }
  normal { granite 0.03 scale 0.03 }
  finish { ambient 0.10 diffuse 0.75 specular 0.15 roughness 0.03 }
}

// ---------------------------------------------------------------- ceiling
#declare CeilingTexture = texture {
  pigment { granite scale 0.4 color_map { [0 srgb <0.84, 0.83, 0.80>] [1 srgb <0.91, 0.90, 0.87>] } }
  normal  { granite 0.05 scale 0.01 }
  finish  { ambient 0.10 diffuse 0.80 }
}

// ---------------------------------------------------------------- the window's reveal
// The cut faces of the opening: painted render (stucco), so the opening reads as a hole.
#declare RevealTexture = texture {
  pigment { granite scale 0.2 color_map { [0 srgb <0.80, 0.78, 0.74>] [1 srgb <0.87, 0.85, 0.81>] } }
  finish  { ambient 0.10 diffuse 0.80 }
}

// ---------------------------------------------------------------- outside
#declare GrassTexture = texture {
  pigment {
    bozo turbulence 0.4 scale 25
    color_map {
      [0.00 srgb <0.30, 0.45, 0.18>]
      [0.35 srgb <0.38, 0.52, 0.20>]
      [0.55 srgb <0.55, 0.58, 0.26>]
      [0.70 srgb <0.33, 0.48, 0.17>]
      [1.00 srgb <0.26, 0.40, 0.16>]
    }
  }
  finish { ambient 0.25 diffuse 0.70 }
}
#declare HillTexture = texture {
  pigment {
    gradient y scale <1, 1.02, 1>
    color_map {
      [0.00 srgb <0.42, 0.55, 0.42>]
      [0.40 srgb <0.50, 0.60, 0.52>]
      [1.00 srgb <0.64, 0.70, 0.72>]
    }
  }
  finish { ambient 0.30 diffuse 0.60 }
}
