// brick_room.pov: the bundled test room (content/brick_room), a 4 x 4 m brick room with a
// window behind the default view, rendered as a panorama from the eye at the origin.
// Run by scripts/make_brick_room.sh, which passes the options below with Declare=NAME=VALUE.
//
// POV-Ray's frame is left-handed, +z forward; the product's frame is right-handed with the
// image centre along -z: a POV point (x, y, z) is (x, y, -z) in the product. The product's
// window wall z = +R is POV's z = -R, so the window sits at azimuth 180, on the panorama's seam.
//
// Options (all optional):
//   CamType   0 = cylinder (default), 1 = spherical (equirectangular, angle 360 180)
//   CamU      cylinder: length of `up`; rows cover y/sqrt(x^2+z^2) from +CamU/2 to -CamU/2
//   Sun       0 = lit from inside only (default), 1 = add the sun (a parallel light) as well
//   SunAz, SunEl  the sun in the PRODUCT frame (degrees), as in the scene file's [light];
//                 also the direction the window's reveal is cut along (see WindowHole below)
//   HillRes   samples per side of the hills' height field (400; lower is a faster parse)
#version 3.7;

#ifndef (CamType) #declare CamType = 0; #end
#ifndef (CamU)    #declare CamU = 3.0;  #end
#ifndef (Sun)     #declare Sun = 0;     #end
#ifndef (SunAz)   #declare SunAz = -170; #end
#ifndef (SunEl)   #declare SunEl = 20;   #end
#ifndef (HillRes) #declare HillRes = 400; #end  // height field samples per side (the script's --tiny lowers it)

global_settings { assumed_gamma 1.0 max_trace_level 6 ambient_light rgb 1 }

#include "materials.inc"

// ---------------------------------------------------------------- the room (POV frame)
#declare RX = 2.0;        // half width: x in [-RX, RX]
#declare RZ = 2.0;        // half depth: z in [-RZ, RZ]
#declare Y0 = -1.5;       // floor (eye 1.5 m above it)
#declare Y1 = 1.0;        // ceiling
#declare T  = 0.08;       // wall, floor and ceiling thickness (outside the room box)
// The window, on POV's wall z = -RZ (the product's z = +RZ): the scene file's rectangle.
#declare WX0 = -0.6; #declare WX1 = 0.6;
#declare WY0 = -0.5; #declare WY1 = 0.6;

// The sun: product to_sun = (cos el sin az, sin el, -cos el cos az); POV negates z.
#declare ToSun = <cos(radians(SunEl)) * sin(radians(SunAz)), sin(radians(SunEl)),
                  cos(radians(SunEl)) * cos(radians(SunAz))>;

camera {
#if (CamType = 0)
  cylinder 1 location <0, 0, 0> direction <0, 0, 1> right <1, 0, 0> up <0, CamU, 0> angle 360
#else
  spherical location <0, 0, 0> direction <0, 0, 1> right <1, 0, 0> up <0, 1, 0> angle 360 180
#end
}

// The opening: a knife edge of zero thickness in the wall's inner plane. The hole through the
// slab is the window rectangle at the inner face (POV z = -RZ) swept outwards along ToSun, so
// the reveal's sides are parallel to the sun's rays and never shade them: the only aperture is
// the rectangle itself, exactly the scene file's [[window]]. (Local box: z = 0 is the inner
// face and z < 0 goes outwards; the matrix shears x and y by ToSun's slope.)
#declare OutX = 0; #declare OutY = 0;
#if (ToSun.z < -0.05)
  #declare OutX = ToSun.x / -ToSun.z;   // sideways per metre outwards
  #declare OutY = ToSun.y / -ToSun.z;
#end
#declare WindowHole = box {
  <WX0, WY0, -(T + 0.05)>, <WX1, WY1, 0.01>
  matrix <1, 0, 0,  0, 1, 0,  -OutX, -OutY, 1,  0, 0, -RZ>
  texture { RevealTexture }
}

// Six slabs whose inner faces lie exactly on the room box; they overlap only outside it.
union {
  difference {                                        // window wall (behind the default view)
    box { <-RX - T, Y0 - T, -RZ - T>, <RX + T, Y1 + T, -RZ> }
    object { WindowHole }
    BrickTextureZ(1.5)
  }
  box { <-RX - T, Y0 - T, RZ>, <RX + T, Y1 + T, RZ + T> BrickTextureZ(2.5) }      // facing the view
  box { <-RX - T, Y0 - T, -RZ - T>, <-RX, Y1 + T, RZ + T> BrickTextureX(3.5) }    // left
  box { <RX, Y0 - T, -RZ - T>, <RX + T, Y1 + T, RZ + T> BrickTextureX(4.5) }      // right
  box { <-RX - T, Y0 - T, -RZ - T>, <RX + T, Y0, RZ + T> texture { FloorTexture } }
  box { <-RX - T, Y1, -RZ - T>, <RX + T, Y1 + T, RZ + T> texture { CeilingTexture } }
}

// ---------------------------------------------------------------- light from inside
// A soft shadowless fill at the eye, and a pendant lamp under the ceiling: a shade open
// downwards (a wide spotlight) with a little light spilling up onto the ceiling. All of them
// shadowless, so there are no shadows at all: the only thing the player adds is the sun.
#declare LampY = Y1 - 0.30;
light_source { <0, 0, 0> rgb <1.00, 0.96, 0.90> * 0.45 shadowless }
light_source { <0, LampY, 0> rgb <1.00, 0.90, 0.75> * 1.00 shadowless
               spotlight point_at <0, -10, 0> radius 60 falloff 88 tightness 0
               fade_distance 1.6 fade_power 2 }
light_source { <0, LampY + 0.05, 0> rgb <1.00, 0.90, 0.75> * 0.30 shadowless
               fade_distance 1.2 fade_power 2 }
union {                                               // the lamp: cord, shade and bulb
  cylinder { <0, LampY + 0.10, 0>, <0, Y1, 0>, 0.004 pigment { rgb 0.05 } }
  cone { <0, LampY + 0.10, 0>, 0.025, <0, LampY - 0.04, 0>, 0.15 open
         texture { pigment { srgb <0.20, 0.30, 0.28> } finish { ambient 0.3 diffuse 0.6 specular 0.3 } }
         interior_texture { pigment { srgb <0.95, 0.92, 0.85> } finish { emission 0.7 diffuse 0 ambient 0 } } }
  sphere { <0, LampY - 0.01, 0>, 0.045
           pigment { srgb <1.0, 0.93, 0.80> } finish { emission 1.0 diffuse 0 ambient 0 } }
  no_shadow
}

// ---------------------------------------------------------------- the sun (reference only)
#if (Sun)
light_source { ToSun * 1000 * RZ rgb <1.00, 0.95, 0.85> * 3.0 parallel point_at <0, 0, 0> }
#end

// ---------------------------------------------------------------- outside
// Lit by its own sun-like light only (light_group with global_lights off), so it looks the
// same in the inside-only and the sunlit renders and the interior lights never reach it.
#declare F_hills = function { pattern { bozo turbulence 0.8 octaves 5 scale 0.12 } }
light_group {
  light_source { <-0.45, 0.45, -1> * 1e5 rgb <1.00, 0.97, 0.90> * 1.1 parallel point_at <0, 0, 0> }
  plane { y, Y0 - 6 texture { GrassTexture } no_shadow }        // the ground, one storey and a bit below
  height_field {                                      // rolling hills far off, flat near the house
    function HillRes, HillRes {
      F_hills(x, y, 0)
      * min(1, max(0, (sqrt((x - 0.5) * (x - 0.5) + (y - 0.5) * (y - 0.5)) - 0.10) / 0.20))
    }
    smooth
    texture { HillTexture }
    translate <-0.5, 0, -0.5> scale <4000, 260, 4000> translate <0, Y0 - 6.2, 0>
    no_shadow
  }
  global_lights off
}

sky_sphere {
  pigment {
    gradient y
    color_map {
      [0.00 srgb <0.80, 0.86, 0.93>]
      [0.08 srgb <0.62, 0.75, 0.90>]
      [0.35 srgb <0.36, 0.56, 0.85>]
      [1.00 srgb <0.22, 0.40, 0.75>]
    }
  }
  pigment {                                           // thin fair-weather clouds
    bozo turbulence 0.7 octaves 5 scale <0.25, 0.06, 0.25>
    color_map {
      [0.00 rgbt <1, 1, 1, 1>]
      [0.55 rgbt <1, 1, 1, 1>]
      [0.75 srgbt <0.97, 0.97, 0.98, 0.35>]
      [1.00 srgbt <1, 1, 1, 0.15>]
    }
  }
}
