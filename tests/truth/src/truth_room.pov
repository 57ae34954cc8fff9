// truth_room.pov: the truth cases' box room (tests/truth, docs/truth.md), POV-Ray 3.7.
// POV's frame: left-handed, +y up, +z forward; the window is in the wall z = +R (the product's
// z = -2). The case's camera, outside light and window hole come from case.inc, which
// scripts/make_truth.sh writes per case and render: TruthCamera, TruthLight (declared only in
// the lit render) and TruthHole (the four planes through the window's edges along the light).
//
// Walls, floor and ceiling are slabs whose inner faces lie exactly on the room box. The window
// is a knife edge: the hole through its slab is the window rectangle at the inner face swept
// along the light's own rays, so its sides never shade; the only aperture is the rectangle.
// Inside light only (ambient + a shadowless fill at the eye): nothing inside casts shadows, and
// the two renders differ only where the outside light arrives.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb 1 max_trace_level 5 }

#declare R = 2.0;  #declare H0 = 1.5;  #declare H1 = 1.0;  #declare TW = 0.05;
#declare X0 = -0.6;  #declare X1 = 0.6;  #declare Y0 = -0.5;  #declare Y1 = 0.6;

#include "case.inc"
camera { TruthCamera }
#ifdef (TruthLight) light_source { TruthLight } #end
light_source { <0, 0, 0> rgb 0.35 shadowless }
background { rgb <0.55, 0.65, 0.85> }          // the sky through the window: no light reaches it

#declare Surface = finish { ambient 0.08 diffuse 0.6 specular 0 }
#declare Brick = texture {
  pigment { brick rgb <0.78, 0.76, 0.70>, rgb <0.52, 0.30, 0.24> brick_size <0.225, 0.075, 0.225> mortar 0.01 }
  finish { Surface } }
#declare Floor = texture { pigment { checker rgb 0.22, rgb 0.42 scale 0.5 } finish { Surface } }
#declare Ceiling = texture { pigment { rgb 0.45 } finish { Surface } }

// Floor and ceiling, then the four walls (each slab covers the corners it shares).
box { <-R - TW, -H0 - TW, -R - TW>, <R + TW, -H0, R + TW> texture { Floor } }
box { <-R - TW, H1, -R - TW>, <R + TW, H1 + TW, R + TW> texture { Ceiling } }
box { <-R - TW, -H0 - TW, -R - TW>, <-R, H1 + TW, R + TW> texture { Brick } }
box { <R, -H0 - TW, -R - TW>, <R + TW, H1 + TW, R + TW> texture { Brick } }
box { <-R - TW, -H0 - TW, -R - TW>, <R + TW, H1 + TW, -R> texture { Brick } }
difference {
  box { <-R - TW, -H0 - TW, R>, <R + TW, H1 + TW, R + TW> }
  intersection { TruthHole }
  texture { Brick }
}
