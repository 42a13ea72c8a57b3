//! Region tests. Counts marked "LIGGGHTS" were obtained with the Debian `liggghts` 3.8.0
//! binary: a deck with `atom_style granular`, `boundary f f f`, `units si`, the box region
//! and `create_box 1 box`, the lattice, the region, `create_atoms 1 region R`; the number is
//! its `Created N atoms` line.

use super::testutil::{p, Line, Store};
use super::*;
use crate::engine::lattice::Lattice;

/// The points LIGGGHTS would create: `lattice LATTICE` in the box, inside region `id`.
fn created(store: &Store, lattice: &str, id: &str) -> Vec<Vec3> {
    let line = Line::new(&format!("lattice {lattice}"));
    let lattice = Lattice::parse(line.args()).unwrap();
    let domain = store.domain.as_ref().unwrap();
    let region = store.regions[id].as_ref();
    lattice.create_atoms_points(domain.lo, domain.hi, Some(region))
}

fn unit_box() -> Store {
    Store::new().with_box([-3.0; 3], [3.0; 3])
}

#[test]
fn block_includes_its_faces() {
    let mut s = unit_box();
    let r = s.define("region R block 0 2 0 2 0 2");
    assert!(r.contains(&p(1.0, 1.0, 1.0)));
    assert!(r.contains(&p(0.0, 2.0, 1.0)));
    assert!(r.contains(&p(2.0, 2.0, 2.0)));
    assert!(!r.contains(&p(2.0 + 1e-12, 1.0, 1.0)));
    assert!(!r.contains(&p(1.0, -1e-12, 1.0)));
    // LIGGGHTS: region box block -1 5 -1 5 -1 5; lattice sc 1.0; block 0 2 0 2 0 2 -> 27.
    let mut s = Store::new().with_box([-1.0; 3], [5.0; 3]);
    s.define("region R block 0 2 0 2 0 2");
    assert_eq!(created(&s, "sc 1.0", "R").len(), 27);
}

#[test]
fn a_flat_block_is_allowed_and_an_inverted_one_is_not() {
    let mut s = Store::new().with_box([0.0; 3], [4.0; 3]);
    // LIGGGHTS: block 1 1 0 1 0 1 on sc 1 in box 0..4 -> 4 atoms; block 1 0 ... -> error.
    s.define("region R block 1 1 0 1 0 1");
    assert_eq!(created(&s, "sc 1", "R").len(), 4);
    let e = s.error("region Q block 1 0 0 1 0 1");
    assert!(e.message.contains("above"), "{}", e.message);
}

#[test]
fn inf_and_edge_bounds() {
    let mut s = Store::new().with_box([0.0; 3], [4.0; 3]);
    let r = s.define("region b2 block 1 EDGE INF INF 2 3");
    assert_eq!(
        r.bounding_box(),
        Some((p(1.0, -INF, 2.0), p(4.0, INF, 3.0)))
    );
    assert!(r.contains(&p(4.0, -1e19, 2.5)));
    // LIGGGHTS: same deck, lattice sc 1 -> 24 (x 1..3 as the box excludes x = 4).
    assert_eq!(created(&s, "sc 1", "b2").len(), 24);

    let mut none = Store::new();
    let e = none.error("region box block 0 4 0 EDGE 0 4");
    assert!(
        e.message.contains("EDGE needs the simulation box"),
        "{}",
        e.message
    );
    assert_eq!(e.loc.unwrap().col, 24);
    let e = none.error("region box block 0 4 0 INF 0 4");
    assert!(e.message.contains("INF needs the simulation box"));
}

#[test]
fn sphere_surface_is_inside_and_side_out_is_the_complement() {
    let mut s = unit_box();
    let r = s.define("region s sphere 0 0 0 2");
    assert!(r.contains(&p(0.0, 0.0, 0.0)));
    assert!(r.contains(&p(0.0, 2.0, 0.0)));
    assert!(!r.contains(&p(1.5, 1.5, 0.0)));
    assert_eq!(
        r.bounding_box(),
        Some((p(-2.0, -2.0, -2.0), p(2.0, 2.0, 2.0)))
    );
    // LIGGGHTS: box -3..3, lattice sc 1: sphere 0 0 0 2 -> 33; with side out -> 183.
    assert_eq!(created(&s, "sc 1", "s").len(), 33);
    let out = s.define("region s2 sphere 0 0 0 2 side out");
    assert!(!out.contains(&p(0.0, 2.0, 0.0)));
    assert!(out.contains(&p(0.0, 2.5, 0.0)));
    assert_eq!(out.bounding_box(), None);
    assert_eq!(created(&s, "sc 1", "s2").len(), 183);
}

#[test]
fn sphere_compares_the_distance_not_its_square() {
    // (0, 3*0.1, -4*0.1) has squared distance 0.25000000000000006 > 0.25, but the distance
    // rounds to 0.5: LIGGGHTS counts it inside. LIGGGHTS: box -1..1, lattice sc 0.1,
    // sphere 0 0 0 0.5 -> 515 atoms (the squared test would give 491).
    let mut s = Store::new().with_box([-1.0; 3], [1.0; 3]);
    let r = s.define("region R sphere 0 0 0 0.5");
    assert!(r.contains(&p(0.0, -0.30000000000000004, -0.4)));
    assert_eq!(created(&s, "sc 0.1", "R").len(), 515);
    // LIGGGHTS: sphere 0.1 -0.2 0.3 0.7 -> 1374.
    s.define("region R2 sphere 0.1 -0.2 0.3 0.7");
    assert_eq!(created(&s, "sc 0.1", "R2").len(), 1374);
}

#[test]
fn sphere_radius_zero_is_a_point_and_negative_is_refused() {
    let mut s = unit_box();
    let r = s.define("region b2 sphere 1 1 1 0");
    assert!(r.contains(&p(1.0, 1.0, 1.0)));
    assert!(!r.contains(&p(1.0, 1.0, 1.0 + 1e-15)));
    let e = s.error("region b3 sphere 1 1 1 -1");
    assert!(e.message.contains("negative"));
    assert_eq!(e.loc.unwrap().col, 24);
    let e = s.error("region b4 sphere 1 1 1 v_r");
    assert!(e.message.starts_with("not supported yet"), "{}", e.message);
}

#[test]
fn cylinder_contains_and_counts() {
    let mut s = unit_box();
    let r = s.define("region c cylinder z 0 0 2 0 2");
    assert!(r.contains(&p(2.0, 0.0, 0.0)));
    assert!(r.contains(&p(0.0, -2.0, 2.0)));
    assert!(!r.contains(&p(0.0, 0.0, 2.1)));
    assert!(!r.contains(&p(1.5, 1.5, 1.0)));
    assert_eq!(
        r.bounding_box(),
        Some((p(-2.0, -2.0, 0.0), p(2.0, 2.0, 2.0)))
    );
    // LIGGGHTS: box -3..3, sc 1, cylinder z 0 0 2 0 2 -> 39.
    assert_eq!(created(&s, "sc 1", "c").len(), 39);
    // c1, c2 are (y, z) for an x axis.
    let r = s.define("region cx cylinder x 1 2 0.5 INF EDGE");
    assert!(r.contains(&p(-1e10, 1.5, 2.0)));
    assert!(r.contains(&p(3.0, 1.0, 2.5)));
    assert!(!r.contains(&p(0.0, 2.0, 1.0)));
    // LIGGGHTS: box -1..1, sc 0.1, cylinder z 0.1 0.1 0.5 -0.3 0.3 -> 395;
    // cylinder x 0.3 -0.1 0.5 INF 0.2 -> 988.
    let mut s = Store::new().with_box([-1.0; 3], [1.0; 3]);
    s.define("region y1 cylinder z 0.1 0.1 0.5 -0.3 0.3");
    assert_eq!(created(&s, "sc 0.1", "y1").len(), 395);
    s.define("region y2 cylinder x 0.3 -0.1 0.5 INF 0.2");
    assert_eq!(created(&s, "sc 0.1", "y2").len(), 988);
    let e = s.error("region bad cylinder z 0 0 0 0 1");
    assert!(e.message.contains("positive"));
    let e = s.error("region bad cylinder w 0 0 1 0 1");
    assert!(e.message.contains("axis"), "{}", e.message);
}

#[test]
fn cone_contains_and_counts() {
    let mut s = unit_box();
    let r = s.define("region k cone z 0 0 2 0 0 2");
    assert!(r.contains(&p(2.0, 0.0, 0.0)));
    assert!(r.contains(&p(1.0, 0.0, 1.0)));
    assert!(r.contains(&p(0.0, 0.0, 2.0)));
    assert!(!r.contains(&p(1.0, 0.1, 1.0)));
    assert!(!r.contains(&p(0.0, 0.0, -0.1)));
    assert_eq!(
        r.bounding_box(),
        Some((p(-2.0, -2.0, 0.0), p(2.0, 2.0, 2.0)))
    );
    // LIGGGHTS: box -3..3, sc 1, cone z 0 0 2 0 0 2 -> 19 (13 + 5 + the apex).
    assert_eq!(created(&s, "sc 1", "k").len(), 19);
    // LIGGGHTS: box -1..1, sc 0.1: cone z 0 0 0.5 0.1 -0.2 0.6 -> 296;
    // cone x 0.1 0.2 0.0 0.7 -0.3 0.4 -> 419.
    let mut s = Store::new().with_box([-1.0; 3], [1.0; 3]);
    s.define("region k1 cone z 0 0 0.5 0.1 -0.2 0.6");
    assert_eq!(created(&s, "sc 0.1", "k1").len(), 296);
    s.define("region k2 cone x 0.1 0.2 0.0 0.7 -0.3 0.4");
    assert_eq!(created(&s, "sc 0.1", "k2").len(), 419);
    for bad in [
        "region e cone z 0 0 0 0 0 1",
        "region e cone z 0 0 -1 1 0 1",
        "region e cone z 0 0 1 1 1 1",
        "region e cone z 0 0 1 1 INF EDGE",
    ] {
        s.error(bad);
    }
}

#[test]
fn plane_keeps_the_side_the_normal_points_to() {
    let mut s = unit_box();
    let r = s.define("region P plane 0 0 1 0 0 5");
    assert!(r.contains(&p(7.0, -9.0, 1.0)));
    assert!(r.contains(&p(0.0, 0.0, 3.0)));
    assert!(!r.contains(&p(0.0, 0.0, 0.999)));
    assert_eq!(r.bounding_box(), None);
    // LIGGGHTS: box -3..3, sc 1: plane 0 0 1 0 0 1 -> 72; side out -> 144.
    assert_eq!(created(&s, "sc 1", "P").len(), 72);
    s.define("region P2 plane 0 0 1 0 0 1 side out");
    assert_eq!(created(&s, "sc 1", "P2").len(), 144);
    // LIGGGHTS: box -1..1, sc 0.1: plane 0.1 0.2 0.3 1 1 1 -> 1975; ... 1 2 2 -> 1893.
    let mut s = Store::new().with_box([-1.0; 3], [1.0; 3]);
    s.define("region p1 plane 0.1 0.2 0.3 1 1 1");
    assert_eq!(created(&s, "sc 0.1", "p1").len(), 1975);
    s.define("region p2 plane 0.1 0.2 0.3 1 2 2");
    assert_eq!(created(&s, "sc 0.1", "p2").len(), 1893);
    assert!(s
        .error("region p3 plane 0 0 0 0 0 0")
        .message
        .contains("zero"));
}

#[test]
fn prism_is_a_tilted_box_with_faces_included() {
    let mut s = unit_box();
    let r = s.define("region q prism 0 2 0 2 0 2 1 0 0");
    assert!(r.contains(&p(0.0, 0.0, 0.0)));
    assert!(r.contains(&p(3.0, 2.0, 2.0)));
    assert!(r.contains(&p(1.0, 2.0, 1.0)));
    assert!(!r.contains(&p(0.0, 1.0, 1.0)));
    assert!(!r.contains(&p(2.6, 1.0, 1.0)));
    assert_eq!(r.bounding_box(), Some((p(0.0, 0.0, 0.0), p(3.0, 2.0, 2.0))));
    // LIGGGHTS: box -3..3, sc 1, prism 0 2 0 2 0 2 1 0 0 -> 21 atoms, the first layer
    // (0,0) (1,0) (2,0) (1,1) (2,1) (1,2) (2,2).
    let points = created(&s, "sc 1", "q");
    assert_eq!(points.len(), 21);
    let layer: Vec<(f64, f64)> = points[..7].iter().map(|x| (x.x, x.y)).collect();
    let expected = [
        (0., 0.),
        (1., 0.),
        (2., 0.),
        (1., 1.),
        (2., 1.),
        (1., 2.),
        (2., 2.),
    ];
    assert_eq!(layer, expected);
    // LIGGGHTS: box -1..1, sc 0.1: prism -0.3 0.3 -0.2 0.4 -0.5 0.1 0.1 0.2 0.3 -> 272,
    // with tilts -0.3 0.1 -0.2 -> 251.
    let mut s = Store::new().with_box([-1.0; 3], [1.0; 3]);
    s.define("region q1 prism -0.3 0.3 -0.2 0.4 -0.5 0.1 0.1 0.2 0.3");
    assert_eq!(created(&s, "sc 0.1", "q1").len(), 272);
    let r = s.define("region q2 prism -0.3 0.3 -0.2 0.4 -0.5 0.1 -0.3 0.1 -0.2");
    let (lo, hi) = r.bounding_box().unwrap();
    assert!((lo - p(-0.6, -0.4, -0.5)).norm() < 1e-15);
    assert!((hi - p(0.4, 0.4, 0.1)).norm() < 1e-15);
    assert_eq!(created(&s, "sc 0.1", "q2").len(), 251);
    assert!(s
        .error("region e prism 0 0 0 1 0 1 0 0 0")
        .message
        .contains("zero thickness"));
    assert!(s
        .error("region e prism INF INF 0 1 0 1 1 0 0")
        .message
        .contains("tilt"));
    s.define("region ok prism INF INF 0 1 0 1 0 0 0");
}

#[test]
fn union_and_intersect() {
    let mut s = unit_box();
    s.define("region a sphere 0 0 0 2");
    s.define("region b block 0 3 -3 3 -3 3");
    let u = s.define("region u union 2 a b");
    assert!(u.contains(&p(-2.0, 0.0, 0.0)));
    assert!(u.contains(&p(3.0, 3.0, 3.0)));
    assert!(!u.contains(&p(-1.5, -1.5, 0.0)));
    assert_eq!(
        u.bounding_box(),
        Some((p(-2.0, -3.0, -3.0), p(3.0, 3.0, 3.0)))
    );
    let i = s.define("region i intersect 2 a b");
    assert!(i.contains(&p(0.0, 2.0, 0.0)));
    assert!(!i.contains(&p(-1.0, 0.0, 0.0)));
    assert!(!i.contains(&p(2.5, 0.0, 0.0)));
    assert_eq!(
        i.bounding_box(),
        Some((p(0.0, -2.0, -2.0), p(2.0, 2.0, 2.0)))
    );
    s.define("region uo union 2 a b side out");
    s.define("region io intersect 2 a b side out");
    // LIGGGHTS: box -3..3, sc 1 -> union 118, intersect 23, union side out 98,
    // intersect side out 193.
    let counts: Vec<usize> = ["u", "i", "uo", "io"]
        .iter()
        .map(|id| created(&s, "sc 1", id).len())
        .collect();
    assert_eq!(counts, [118, 23, 98, 193]);
    // An unbounded member: the union is unbounded, the intersection keeps the bounded box.
    s.define("region pl plane 0 0 0 1 0 0");
    assert_eq!(s.define("region u2 union 2 a pl").bounding_box(), None);
    let b = s.define("region i2 intersect 2 pl a").bounding_box();
    assert_eq!(b, Some((p(-2.0, -2.0, -2.0), p(2.0, 2.0, 2.0))));
    // Members are copies: deleting one later leaves the union working.
    s.run("region a delete").unwrap();
    assert!(s.regions["u"].contains(&p(-2.0, 0.0, 0.0)));
}

#[test]
fn union_of_three_with_side_out_matches_liggghts() {
    // LIGGGHTS: box -1..1, sc 0.1; a = sphere 0 0 0 0.5, b = block 0 0.6 -0.4 0.4 -1 1,
    // c = cylinder z 0.2 0.2 0.3 -0.2 0.2: union 3 a b c -> 1304, intersect 3 a b c -> 112,
    // intersect 2 a b side out -> 7704, union 2 a c side out -> 7462.
    let mut s = Store::new().with_box([-1.0; 3], [1.0; 3]);
    s.define("region a sphere 0 0 0 0.5");
    s.define("region b block 0 0.6 -0.4 0.4 -1 1");
    s.define("region c cylinder z 0.2 0.2 0.3 -0.2 0.2");
    s.define("region U union 3 a b c");
    s.define("region I intersect 3 a b c");
    s.define("region X intersect 2 a b side out");
    s.define("region V union 2 a c side out");
    let counts: Vec<usize> = ["U", "I", "X", "V"]
        .iter()
        .map(|id| created(&s, "sc 0.1", id).len())
        .collect();
    assert_eq!(counts, [1304, 112, 7704, 7462]);
}

#[test]
fn lattice_units_scale_each_style_as_the_manual_says() {
    let mut s = unit_box();
    s.lattice = Some(p(2.0, 3.0, 4.0));
    let b = s.define("region b block 0 1 0 1 -1 1 units lattice");
    assert_eq!(
        b.bounding_box(),
        Some((p(0.0, 0.0, -4.0), p(2.0, 3.0, 4.0)))
    );
    let b = s.define("region b2 block 0 1 EDGE INF 0 1 units lattice");
    assert_eq!(
        b.bounding_box(),
        Some((p(0.0, -3.0, 0.0), p(2.0, INF, 4.0)))
    );
    // Sphere: centre by x, y, z; radius by x.
    let r = s.define("region s sphere 1 1 1 1 units lattice");
    assert_eq!(r.bounding_box(), Some((p(0.0, 1.0, 2.0), p(4.0, 5.0, 6.0))));
    // Cylinder along y: c1 = x, c2 = z; radius by the c1 (x) spacing; lo/hi by y.
    let r = s.define("region c cylinder y 1 1 1 0 1 units lattice");
    assert_eq!(r.bounding_box(), Some((p(0.0, 0.0, 2.0), p(4.0, 3.0, 6.0))));
    // Cone along x: c1 = y, c2 = z, radii by the y spacing.
    let r = s.define("region k cone x 0 0 1 2 0 1 units lattice");
    assert_eq!(
        r.bounding_box(),
        Some((p(0.0, -6.0, -6.0), p(2.0, 6.0, 6.0)))
    );
    // Prism: xy, xz by x; yz by y.
    let r = s.define("region q prism 0 1 0 1 0 1 1 0 1 units lattice");
    assert_eq!(r.bounding_box(), Some((p(0.0, 0.0, 0.0), p(4.0, 6.0, 4.0))));
    // LIGGGHTS: box -1..1, sc 0.1: sphere 1 2 3 5 units lattice -> 510;
    // prism -3 3 -2 4 -5 1 1 2 3 units lattice -> 275.
    let mut s = Store::new().with_box([-1.0; 3], [1.0; 3]);
    s.lattice = Some(Vec3::repeat(0.1));
    s.define("region s5 sphere 1 2 3 5 units lattice");
    assert_eq!(created(&s, "sc 0.1", "s5").len(), 510);
    s.define("region q4 prism -3 3 -2 4 -5 1 1 2 3 units lattice");
    assert_eq!(created(&s, "sc 0.1", "q4").len(), 275);
    // `units box` after `units lattice`: the last one wins.
    let r = s.define("region last block 0 1 0 1 0 1 units lattice units box");
    assert_eq!(r.bounding_box(), Some((p(0.0, 0.0, 0.0), p(1.0, 1.0, 1.0))));
}

#[test]
fn lattice_units_without_a_lattice_is_an_error_with_a_hint() {
    let mut s = Store::new();
    let e = s.error("region R block 0 1 0 1 0 1 units lattice");
    assert!(e.message.contains("needs a lattice"), "{}", e.message);
    assert!(e.hint.unwrap().contains("lattice STYLE SCALE"));
    assert_eq!(e.loc.unwrap().col, 34);
    // Union and intersect refuse units lattice, as LIGGGHTS does.
    let mut s = unit_box();
    s.lattice = Some(Vec3::repeat(1.0));
    s.define("region a sphere 0 0 0 1");
    let e = s.error("region u union 2 a a units lattice");
    assert!(e.message.contains("does not accept"));
    s.define("region u union 2 a a units box");
}

#[test]
fn keywords_and_their_errors() {
    let mut s = unit_box();
    let e = s.error("region R sphere 0 0 0 1 move v_a NULL NULL");
    assert_eq!(e.message, "not supported yet: region keyword move");
    assert_eq!(e.loc.unwrap().col, 25);
    let e = s.error("region R sphere 0 0 0 1 rotate v_t 0 0 0 0 0 1");
    assert_eq!(e.message, "not supported yet: region keyword rotate");
    let e = s.error("region R sphere 0 0 0 1 side up");
    assert!(
        e.message.contains("expected side (in|out), found 'up'"),
        "{}",
        e.message
    );
    let e = s.error("region R sphere 0 0 0 1 side");
    assert!(e.message.starts_with("missing side"), "{}", e.message);
    let e = s.error("region R sphere 0 0 0 1 side out sid in");
    assert!(e
        .message
        .contains("unknown region keyword 'sid' (did you mean 'side'?)"));
    let e = s.error("region R block -3 3 -3 3 -3 3 foo bar");
    assert!(
        e.message.contains("unexpected argument 'foo'"),
        "{}",
        e.message
    );
    assert!(e.expected.unwrap().starts_with("region ID block"));
    // A union member may be called `side`: the N IDs come before any keyword.
    s.define("region side sphere 0 0 0 1");
    s.define("region other sphere 1 0 0 1");
    let u = s.define("region u union 2 side other side out");
    assert!(!u.contains(&p(0.0, 0.0, 0.0)));
    assert!(u.contains(&p(2.5, 0.0, 0.0)));
}

#[test]
fn unknown_style_is_suggested_and_unsupported_style_is_named() {
    let mut s = unit_box();
    let e = s.error("region R blok 0 1 0 1 0 1");
    assert_eq!(
        e.message,
        "unknown region style 'blok' (did you mean 'block'?)"
    );
    assert_eq!(e.loc.unwrap().col, 10);
    let e = s.error("region R wedge axis y center 0 0 radius 10 bounds 0 10 angle0 0 angle 45");
    assert_eq!(e.message, "not supported yet: region wedge");
    let e = s.error("region R mesh/tet file a.vtk scale 1 move 0 0 0 rotate 0 0 0");
    assert_eq!(e.message, "not supported yet: region mesh/tet");
    let names: Vec<&str> = registry().names().collect();
    assert_eq!(
        names,
        [
            "block",
            "cylinder",
            "sphere",
            "cone",
            "plane",
            "prism",
            "union",
            "intersect"
        ]
    );
    for name in names {
        assert!(!unsupported().contains(&name));
    }
}

#[test]
fn missing_arguments_are_located_at_the_end_of_the_line() {
    let mut s = unit_box();
    let e = s.error("region R block 0 1 0 1 0");
    assert_eq!(e.message, "missing zhi");
    assert_eq!(e.loc.unwrap().col, 25);
    assert!(e.expected.unwrap().contains("XLO XHI"));
    let e = s.error("region R cylinder z 0 0 1");
    assert_eq!(e.message, "missing lo");
    let e = s.error("region R sphere 0 0 x 1");
    assert_eq!(e.message, "expected a number for centre z, found 'x'");
    assert_eq!(e.loc.unwrap().col, 21);
    let e = s.error("region R");
    assert_eq!(e.message, "missing region style");
    let e = s.error("region R union 3 a");
    assert!(
        e.message.starts_with("unknown region ID 'a'"),
        "{}",
        e.message
    );
    s.define("region a sphere 0 0 0 1");
    let e = s.error("region R union 3 a a");
    assert_eq!(e.message, "missing region ID 3 of 3");
    let e = s.error("region R union 1 a");
    assert!(e.message.contains("N >= 2"));
}

#[test]
fn unknown_region_id_in_union_is_located_with_a_suggestion() {
    let mut s = unit_box();
    s.define("region sphere1 sphere 0 0 0 1");
    s.define("region sphere2 sphere 1 0 0 1");
    let e = s.error("region u union 2 sphere1 sphere3");
    assert_eq!(
        e.message,
        "unknown region ID 'sphere3' (did you mean 'sphere1' or 'sphere2'?)"
    );
    assert_eq!(e.loc.unwrap().col, 26);
    assert!(e.hint.is_some());
    let e = s.error("region i intersect 2 sphere2 blob");
    assert!(e.message.starts_with("unknown region ID 'blob'"));
}

#[test]
fn ids_are_new_and_delete_needs_a_defined_id() {
    let mut s = unit_box();
    s.define("region box block -3 3 -3 3 -3 3");
    let e = s.error("region box block -3 3 -3 3 -3 3");
    assert_eq!(e.message, "region ID 'box' is already defined");
    let e = s.error("region bx delete");
    assert_eq!(e.message, "unknown region ID 'bx' (did you mean 'box'?)");
    s.run("region box delete").unwrap();
    assert!(s.regions.is_empty());
    s.define("region box block -3 3 -3 3 -3 3");
    let e = s.error("region box delete now");
    assert!(e.message.contains("unexpected argument 'now'"));
    let e = s.error("region a-b sphere 0 0 0 1");
    assert!(e.message.contains("letters, digits and underscores"));
}

#[test]
fn parse_region_command_returns_define_and_delete() {
    let regions = IndexMap::<String, Box<dyn Region>>::new();
    let ctx = RegionContext::new(None, None, &regions);
    let line = Line::new("region R sphere 1 2 3 4 side out");
    match parse_region_command(line.args(), &ctx).unwrap() {
        RegionCommand::Define(id, r) => {
            assert_eq!(id, "R");
            assert_eq!(r.style(), "sphere");
            assert!(!r.contains(&p(1.0, 2.0, 3.0)));
            assert!(r.clone().contains(&p(10.0, 2.0, 3.0)));
        }
        other => panic!("{other:?}"),
    }
    let mut regions = HashMap::<String, Box<dyn Region>>::new();
    regions.insert(
        "R".into(),
        Box::new(Sphere {
            center: p(0.0, 0.0, 0.0),
            radius: 1.0,
        }),
    );
    let ctx = RegionContext::new(None, None, &regions);
    let line = Line::new("region R delete");
    assert!(matches!(
        parse_region_command(line.args(), &ctx).unwrap(),
        RegionCommand::Delete(id) if id == "R"
    ));
    let ctx = RegionContext::new(None, None, &NoRegions);
    let line = Line::new("region R delete");
    assert!(parse_region_command(line.args(), &ctx).is_err());
}

#[test]
fn contains_sphere_needs_the_whole_sphere_inside() {
    let mut s = unit_box();
    let block = s.define("region B block 0 2 0 2 0 2");
    assert!(block.contains_sphere(&p(1.0, 1.0, 1.0), 1.0));
    assert!(!block.contains_sphere(&p(1.0, 1.0, 0.9), 1.0));
    assert!(block.contains(&p(1.0, 1.0, 0.1)));
    assert!(!block.contains_sphere(&p(1.0, 1.0, 0.1), 0.2));
    let sphere = s.define("region S sphere 0 0 0 2");
    assert!(sphere.contains_sphere(&p(0.5, 0.5, 0.5), 1.0));
    // |x| = 1.0392, so |x| + 1 > 2 although the probe points along the axes are inside.
    assert!(!sphere.contains_sphere(&p(0.6, 0.6, 0.6), 1.0));
    let cylinder = s.define("region C cylinder z 0 0 1 -1 1");
    assert!(cylinder.contains_sphere(&p(0.0, 0.0, 0.0), 0.5));
    assert!(!cylinder.contains_sphere(&p(0.0, 0.0, 0.6), 0.5));
    assert!(!cylinder.contains_sphere(&p(0.4, 0.4, 0.0), 0.5));
    // The default test (the outside of a sphere).
    let out = s.define("region O sphere 0 0 0 1 side out");
    assert!(out.contains_sphere(&p(2.5, 0.0, 0.0), 1.0));
    assert!(!out.contains_sphere(&p(1.5, 0.0, 0.0), 1.0));
}
