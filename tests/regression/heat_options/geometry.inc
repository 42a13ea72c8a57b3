# Shared by the decks of case heat_options: six fixed spheres (no integrator) of two types,
# contacts with each other and with three primitive walls.
atom_style      granular
atom_modify     map array
boundary        f f f
newton          off
communicate     single vel yes
units           si

region          reg block -0.01 0.02 -0.01 0.02 -0.01 0.02 units box
create_box      2 reg

neighbor        0.001 bin
neigh_modify    delay 0

fix             m1 all property/global youngsModulus peratomtype 5.e6 5.e6
fix             m2 all property/global poissonsRatio peratomtype 0.45 0.3
fix             m3 all property/global coefficientRestitution peratomtypepair 2 0.5 0.5 0.5 0.5
fix             m4 all property/global coefficientFriction peratomtypepair 2 0.3 0.3 0.3 0.3
fix             m5 all property/global youngsModulusOriginal peratomtype 5.e7 1.e8

pair_style      gran model hertz tangential history
pair_coeff      * *

timestep        1.0e-5

fix             ftco all property/global thermalConductivity peratomtype 50. 20.
fix             ftca all property/global thermalCapacity peratomtype 500. 900.

# floor at 350 K (projection area), a side wall at 450 K (constant area), a wall with a
# negative temperature (no heat exchange), all before the heat fix
fix             zw all wall/gran model hertz tangential history primitive type 2 zplane 0.0 temperature 350. contact_area projection
fix             xw all wall/gran model hertz tangential history primitive type 1 xplane -0.009 temperature 450. contact_area constant 1.e-6
fix             yw all wall/gran model hertz tangential history primitive type 1 yplane 0.0026 temperature -1.

# 1: on the floor; 2 touches 1; 3 (outside the heat group) touches 2 and the floor;
# 4 touches the side wall; 5 is alone with a heat source; 6 touches 1 and the floor
create_atoms    1 single  0.004   0.004  0.0019 units box
create_atoms    2 single  0.0074  0.004  0.0019 units box
create_atoms    1 single  0.0108  0.004  0.0019 units box
create_atoms    2 single -0.0076  0.004  0.008  units box
create_atoms    1 single  0.01    0.015  0.015  units box
create_atoms    1 single  0.004   0.0079 0.0019 units box
set             type 1 diameter 0.004 density 2500
set             type 2 diameter 0.003 density 2500
velocity        all set 0.0 0.0 0.0 units box
group           hot id 1 2 4 5 6
