# Settling bed (included by in.settle_N, which set ${seed}): 400 spheres (r 2 mm, rho 2500)
# inserted at once by insert/pack into a 30 x 30 x 100 mm box, settling under gravity on
# a zplane wall between x and y plane walls (hertz, tangential history, e 0.5, mu 0.5).
# Final thermo line: atoms, kinetic energy, max z, mean z (xcm), centres in the slab
# 4 mm < z < 16 mm (packing fraction = nslab * 3.351032e-8 / 1.08e-5).
atom_style      granular
atom_modify     map array
boundary        f f f
newton          off
communicate     single vel yes
units           si
region          reg block 0.0 0.03 0.0 0.03 0.0 0.1 units box
create_box      1 reg
neighbor        0.001 bin
neigh_modify    delay 0
fix             m1 all property/global youngsModulus peratomtype 5.e6
fix             m2 all property/global poissonsRatio peratomtype 0.45
fix             m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix             m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style      gran model hertz tangential history
pair_coeff      * *
timestep        1.0e-5
fix             gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix             zwall all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix             xwall1 all wall/gran model hertz tangential history primitive type 1 xplane 0.0
fix             xwall2 all wall/gran model hertz tangential history primitive type 1 xplane 0.03
fix             ywall1 all wall/gran model hertz tangential history primitive type 1 yplane 0.0
fix             ywall2 all wall/gran model hertz tangential history primitive type 1 yplane 0.03
fix             pts1 all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.002
fix             pdd1 all particledistribution/discrete 15485867 1 pts1 1.0
fix             ins all insert/pack seed ${seed} distributiontemplate pdd1 insert_every once overlapcheck yes all_in yes particles_in_region 400 region reg
fix             integr all nve/sphere
region          slab block 0.0 0.03 0.0 0.03 0.004 0.016 units box
variable        zmax equal bound(all,zmax)
variable        zmean equal xcm(all,z)
variable        nslab equal count(all,slab)
thermo_style    custom step atoms ke v_zmax v_zmean v_nslab
thermo          5000
thermo_modify   lost ignore norm no
run             40000
