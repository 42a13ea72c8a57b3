//! The parallel loops give bitwise the same trajectory as the serial ones: a dense FCC bed of
//! overlapping particles run with one and with two threads prints identical 17-digit thermo
//! values. 864 particles (about 4000 listed pairs) are above the pair loop's parallel
//! threshold of 2048 pairs (and have enough contacts for it, [`assert_pairs_in_parallel`]);
//! 8788 are also above the per-particle loops' threshold of 8192
//! particles (nve/sphere, gravity, the neighbour-list check; `engine::parallel`). A sparse
//! jittered bed, whose listed pairs mostly do not touch, takes the pair loop's selecting
//! path (`Kernel::selects`) instead; the same bed with easo liquid bridges and two liquid
//! contents also compares the liquid moved where bridges break.

mod common;

/// The dense bed: FCC, spacing 2.8 mm (nearest neighbours 1.98 mm apart), diameter 2 mm.
const DENSE: &str = "lattice fcc 0.0028 origin 0.25 0.25 0.25";

/// The sparse bed: simple cubic, spacing 2.1 mm (gaps of 0.1 mm, within the skin), jittered
/// by up to 0.1 mm per coordinate so that a few pairs overlap.
const SPARSE: &str = "lattice sc 0.0021 origin 0.25 0.25 0.25";

/// The deck with the `lattice` filling a cube of side `fill` (m) in a box 0.4 mm larger,
/// jittered if sparse.
fn deck(fill: f64, lattice: &str) -> String {
    deck_of_block(fill, fill, lattice)
}

/// [`deck`] filling a block `fill` wide in x and y and `height` high (m).
fn deck_of_block(fill: f64, height: f64, lattice: &str) -> String {
    let jitter = if lattice == SPARSE {
        "displace_atoms  all random 0.0001 0.0001 0.0001 15485863 units box"
    } else {
        ""
    };
    let hi = fill + 0.0004;
    let top = height + 0.0004;
    format!(
        "
atom_style      granular
boundary        f f f
units           si
region          domain block -0.0002 {hi} -0.0002 {hi} -0.0002 {top} units box
create_box      1 domain
neighbor        0.0004 bin
neigh_modify    delay 0
fix m1 all property/global youngsModulus peratomtype 5.e6
fix m2 all property/global poissonsRatio peratomtype 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style      gran model hertz tangential history
pair_coeff      * *
timestep        1e-5
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix wz1 all wall/gran model hertz tangential history primitive type 1 zplane -0.0002
{lattice}
region          fill block 0 {fill} 0 {fill} 0 {height} units box
create_atoms    1 region fill
{jitter}
set             group all diameter 0.00200 density 2500
velocity        all set 0.01 0 -0.02 units box
set             atom 7 vx 0.3
fix             integr all nve/sphere
variable        x7 equal x[7]
variable        w7 equal omegay[7]
variable        f100 equal fz[100]
compute         cn all contact/atom
compute         cnsum all reduce sum c_cn
thermo_style    custom step atoms ke v_x7 v_w7 v_f100 c_cnsum
thermo_modify   format float %.17g
thermo          50
run             200
"
    )
}

/// `deck` with its `pair_style` line replaced by `pair` and its `fix nve/sphere` line by
/// `integration`.
fn deck_with(deck: &str, pair: &str, integration: &str) -> String {
    deck.replace("pair_style      gran model hertz tangential history", pair)
        .replace("fix             integr all nve/sphere", integration)
}

/// Runs `text` as `in.deck` with `threads` rayon threads in a fresh directory; returns the
/// directory (for the files the deck wrote) and what the run printed.
fn run(text: &str, threads: &str) -> (tempfile::TempDir, String) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("in.deck"), text).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_wetdem"))
        .args(["-in", "in.deck", "-log", "none"])
        .env("RAYON_NUM_THREADS", threads)
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    (dir, String::from_utf8(out.stdout).unwrap())
}

fn thermo_lines(deck: &str, threads: &str) -> Vec<String> {
    let (_dir, text) = run(deck, threads);
    thermo_of(&text)
}

/// The header and thermo lines of the one run `text` printed.
fn thermo_of(text: &str) -> Vec<String> {
    let lines: Vec<String> = text
        .lines()
        .skip_while(|l| !l.trim_start().starts_with("Step"))
        .take_while(|l| !l.starts_with("Loop time"))
        .map(String::from)
        .collect();
    assert!(
        lines.len() == 6,
        "expected a header and 5 thermo lines:\n{text}"
    );
    lines
}

/// Asserts that the pair loop ran on the threads over the first half of the run (steps 0
/// to 100) of the thermo `lines`: besides 2048 listed pairs, it needs one interacting
/// entry per four particles (`PARALLEL_MIN_INTERACTING_PER_PARTICLE`), and the touching
/// pairs (half the summed contact counts, the last column) are some of the interacting
/// entries. (The smallest dense bed, unconfined, springs apart: by step 150 it has too
/// few contacts left and the rest of the run is serial.)
fn assert_pairs_in_parallel(lines: &[String]) {
    for line in &lines[1..4] {
        let columns: Vec<f64> = line
            .split_whitespace()
            .map(|c| c.parse().unwrap())
            .collect();
        let (atoms, touching) = (columns[1], columns[columns.len() - 1] / 2.0);
        assert!(
            4.0 * touching >= atoms,
            "too few contacts for the parallel pair loop: {line}"
        );
    }
}

/// Runs the bed `deck` with `atoms` particles on one, two and three threads and compares.
/// Three blocks give the pair loop a middle block, which both keeps contributions for an
/// earlier block's particles and receives a later block's.
fn check(deck: &str, atoms: &str) {
    let one = thermo_lines(deck, "1");
    let two = thermo_lines(deck, "2");
    assert_eq!(one, two);
    assert_eq!(one, thermo_lines(deck, "3"));
    assert_eq!(one[1].split_whitespace().nth(1), Some(atoms));
    assert_pairs_in_parallel(&one);
    // The deck really has contacts: the kinetic energy changes from its initial value.
    assert_ne!(
        one[1].split_whitespace().nth(2),
        one[5].split_whitespace().nth(2)
    );
}

#[test]
fn one_and_two_threads_give_bitwise_identical_trajectories() {
    check(&deck(0.0162, DENSE), "864");
}

#[test]
fn one_and_two_threads_agree_with_the_per_particle_loops_parallel() {
    check(&deck(0.0358, DENSE), "8788");
}

#[test]
fn one_and_two_threads_agree_on_a_sparse_bed_through_the_selecting_pair_loop() {
    check(&deck(0.0252, SPARSE), "1728");
}

/// A flat dense bed, 32 x 32 FCC cells wide and 2 high (8192 particles, the per-particle
/// loops' threshold): its lowest layer, 2 x 32 x 32 = 2048 particles at z = 0.7 mm, touches
/// the floor (the next layer, 1.4 mm higher, is beyond the skin), enough near particles
/// for the wall pass's blocks (at least 128 each, `WALL_BLOCK` in `contact::kernel`).
#[test]
fn one_and_two_threads_agree_on_a_wall_pass_in_blocks() {
    check(&deck_of_block(0.0896, 0.0056, DENSE), "8192");
}

/// The sparse bed with easo liquid bridges, the lower half of the particles carrying twice
/// the liquid of the upper half (a bridge between unequal films moves liquid when it
/// breaks), dumping every particle's state and liquid at 17 digits; returns the dump and
/// the number of listed pairs at the end of the run.
fn wet_dump(threads: &str) -> (String, usize) {
    let fill = 0.0252;
    let wet = deck_with(
        &deck(fill, SPARSE),
        "fix lq1 all property/global minSeparationDistanceRatio scalar 1.01
fix lq2 all property/global maxSeparationDistanceRatio scalar 1.1
fix lq3 all property/global surfaceLiquidContentInitial scalar 0.5
fix lq4 all property/global surfaceTension scalar 0.072
fix lq5 all property/global fluidViscosity scalar 0.001
fix lq6 all property/global contactAngle peratomtype 0.5
pair_style      gran model hertz tangential history cohesion easo/capillary/viscous",
        &format!(
            "region half block INF INF INF INF INF {} units box
set region half property/atom surfaceLiquidContent 1.0
fix             integr all nve/sphere
dump d all custom 200 dump.wet id x y z vx vy vz omegax omegay omegaz f_surfaceLiquidContent[0]
dump_modify d sort id format \"%d{}\"",
            fill / 2.0,
            " %.17g".repeat(10)
        ),
    );
    let (dir, printed) = run(&wet, threads);
    assert_pairs_in_parallel(&thermo_of(&printed));
    let pairs = printed
        .lines()
        .find_map(|l| l.strip_prefix("Total # of neighbors = "))
        .and_then(|n| n.trim().parse().ok())
        .expect("the run's neighbour count");
    let dump = std::fs::read_to_string(dir.path().join("dump.wet")).unwrap();
    (dump, pairs)
}

#[test]
fn one_and_two_threads_agree_on_a_wet_bed_whose_bridges_move_liquid() {
    let (one, pairs) = wet_dump("1");
    assert_eq!(one, wet_dump("2").0);
    // Enough pairs for the pair loop's parallel blocks (its threshold is 2048 pairs).
    assert!(
        pairs >= 2048,
        "only {pairs} listed pairs: the pair loop ran serially"
    );
    // Bridges broke between unequal films: some content is neither of the initial two.
    let last = one.rsplit("ITEM: ATOMS").next().unwrap();
    let moved = last
        .lines()
        .skip(1)
        .filter_map(|l| l.split_whitespace().last()?.parse::<f64>().ok())
        .filter(|&c| c != 0.5 && c != 1.0)
        .count();
    assert!(moved > 0, "no bridge moved liquid:\n{last}");
}

/// The dense bed of 8788 particles (per-particle loops, pair loop and so the conduction
/// pass's blocks on the threads) with heat conduction, its lower half at 400 K and the
/// upper at 300 K, dumping each particle's temperature, heat fluxes and (`store_contact_data
/// yes`) conducting contacts' mean area and count at 17 digits.
fn heat_dump(threads: &str) -> String {
    let fill = 0.0358;
    let hot = deck_with(
        &deck(fill, DENSE),
        "fix h1 all property/global thermalConductivity peratomtype 1.0
fix h2 all property/global thermalCapacity peratomtype 800
pair_style      gran model hertz tangential history",
        &format!(
            "fix heat all heat/gran/conduction initial_temperature 300 store_contact_data yes
region half block INF INF INF INF INF {} units box
set region half property/atom Temp 400
fix             integr all nve/sphere
dump d all custom 100 dump.heat id f_Temp[0] f_heatFlux[0] f_directionalHeatFlux[1] f_directionalHeatFlux[2] f_directionalHeatFlux[3] f_contactAreaConduction[0] f_nContactsConduction[0]
dump_modify d sort id format \"%d{}\"",
            fill / 2.0,
            " %.17g".repeat(7)
        ),
    );
    let (dir, printed) = run(&hot, threads);
    assert_pairs_in_parallel(&thermo_of(&printed));
    std::fs::read_to_string(dir.path().join("dump.heat")).unwrap()
}

#[test]
fn one_and_two_threads_agree_on_heat_conduction() {
    let one = heat_dump("1");
    assert_eq!(one, heat_dump("2"));
    // Heat flowed: some temperature is neither of the initial two.
    let last = one.rsplit("ITEM: ATOMS").next().unwrap();
    let warmed = last
        .lines()
        .skip(1)
        .filter_map(|l| l.split_whitespace().nth(1)?.parse::<f64>().ok())
        .filter(|&t| t != 300.0 && t != 400.0)
        .count();
    assert!(warmed > 0, "no heat flowed:\n{last}");
    // Contacts were counted: an interior particle of the FCC bed touches 12.
    let most = last
        .lines()
        .skip(1)
        .filter_map(|l| l.split_whitespace().nth(7)?.parse::<f64>().ok())
        .fold(0.0, f64::max);
    assert_eq!(most, 12.0, "{last}");
}
