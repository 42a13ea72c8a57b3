//! Reads a restart snapshot written by [`super::writer`], refusing (with a message that
//! names the file and the problem) anything that is not a complete, intact snapshot of the
//! format version this build reads: not HDF5, truncated, of another format or version,
//! unfinished, damaged (checksum), or inconsistent.

use super::snapshot::{
    ColumnData, FixData, NeighborData, PairData, ParticleData, PropertyData, Snapshot,
};
use super::{FORMAT, FORMAT_VERSION};
use crate::engine::fix::{FixState, StateValue};
use crate::engine::Units;
use hdf5::types::{TypeDescriptor, VarLenUnicode};
use hdf5::{Group, Location};

/// The signature every HDF5 file starts with (HDF5 File Format Specification, "Format
/// Signature"), at offset 0 for files wetdem writes.
const HDF5_SIGNATURE: &[u8; 8] = b"\x89HDF\r\n\x1a\n";

/// Reads and checks the snapshot at `path`; the error names the file.
pub fn read(path: &str) -> Result<Snapshot, String> {
    let fail = |problem: String| format!("restart file '{path}' {problem}");
    let bytes = std::fs::read(path).map_err(|e| fail(format!("cannot be read: {e}")))?;
    if bytes.len() < 8 || &bytes[..8] != HDF5_SIGNATURE {
        return Err(fail(
            "is not an HDF5 file (no HDF5 signature); wetdem reads only its own HDF5 \
             snapshots, not LIGGGHTS binary restart files"
                .into(),
        ));
    }
    drop(bytes);
    let file = hdf5::File::open(path).map_err(|e| {
        fail(format!(
            "is damaged or truncated (HDF5 cannot open it: {e})"
        ))
    })?;
    let format = read_text_attr(&file, "format")
        .map_err(|_| fail("is an HDF5 file but not a wetdem restart snapshot".into()))?;
    if format != FORMAT {
        return Err(fail(format!(
            "is not a wetdem restart snapshot (its format is '{format}')"
        )));
    }
    let version =
        read_int_attr(&file, "format_version").map_err(|e| fail(format!("is damaged: {e}")))?;
    if version != FORMAT_VERSION {
        return Err(fail(format!(
            "has format version {version}; this wetdem reads version {FORMAT_VERSION}"
        )));
    }
    let stored = file
        .attr("checksum")
        .and_then(|a| a.read_scalar::<u64>())
        .map_err(|_| {
            fail("is incomplete: it has no checksum (the writer did not finish)".into())
        })?;
    let snapshot =
        read_snapshot(&file).map_err(|e| fail(format!("is damaged or incomplete: {e}")))?;
    let computed = snapshot.checksum();
    if computed != stored {
        return Err(fail(format!(
            "is corrupted: its checksum is {stored:016x}, its content gives {computed:016x}"
        )));
    }
    snapshot
        .validate()
        .map_err(|e| fail(format!("is inconsistent: {e}")))?;
    Ok(snapshot)
}

/// An HDF5 error with the object it concerns.
fn at<T>(what: &str, r: hdf5::Result<T>) -> Result<T, String> {
    r.map_err(|e| format!("cannot read {what}: {e}"))
}

fn read_text_attr(loc: &Location, name: &str) -> Result<String, String> {
    at(
        name,
        loc.attr(name)
            .and_then(|a| a.read_scalar::<VarLenUnicode>()),
    )
    .map(|v| v.as_str().to_string())
}

fn read_int_attr(loc: &Location, name: &str) -> Result<i64, String> {
    at(name, loc.attr(name).and_then(|a| a.read_scalar::<i64>()))
}

fn read_real_attr(loc: &Location, name: &str) -> Result<f64, String> {
    at(name, loc.attr(name).and_then(|a| a.read_scalar::<f64>()))
}

fn read_reals_attr(loc: &Location, name: &str) -> Result<Vec<f64>, String> {
    at(name, loc.attr(name).and_then(|a| a.read_raw::<f64>()))
}

fn array<T: hdf5::H5Type>(g: &Group, name: &str) -> Result<Vec<T>, String> {
    at(name, g.dataset(name).and_then(|d| d.read_raw::<T>()))
}

fn string(g: &Group, name: &str) -> Result<String, String> {
    at(
        name,
        g.dataset(name)
            .and_then(|d| d.read_scalar::<VarLenUnicode>()),
    )
    .map(|v| v.as_str().to_string())
}

fn group(parent: &Group, name: &str) -> Result<Group, String> {
    at(name, parent.group(name))
}

/// The names listed in the space-separated attribute `name` (the order things were
/// written in).
fn order(loc: &Location, name: &str) -> Result<Vec<String>, String> {
    Ok(read_text_attr(loc, name)?
        .split(' ')
        .filter(|s| !s.is_empty())
        .map(str::to_string)
        .collect())
}

fn read_snapshot(file: &hdf5::File) -> Result<Snapshot, String> {
    let units = match read_text_attr(file, "units")?.as_str() {
        "si" => Units::Si,
        "cgs" => Units::Cgs,
        other => return Err(format!("unknown units '{other}'")),
    };
    let b = group(file, "box")?;
    let mut box_corners = Vec::with_capacity(12);
    for name in ["lo", "hi", "initial_lo", "initial_hi"] {
        box_corners.extend(read_reals_attr(&b, name)?);
    }
    let a = group(file, "atom_modify")?;
    let groups = at(
        "groups",
        file.dataset("groups")
            .and_then(|d| d.read_raw::<VarLenUnicode>()),
    )?
    .iter()
    .map(|g| g.as_str().to_string())
    .collect();
    let props = group(file, "global_properties")?;
    let properties = order(&props, "order")?
        .iter()
        .map(|name| {
            let ds = at(name, props.dataset(name))?;
            Ok(PropertyData {
                name: name.clone(),
                fix_id: read_text_attr(&ds, "fix_id")?,
                style: read_text_attr(&ds, "style")?,
                size: read_int_attr(&ds, "size")?,
                values: at(name, ds.read_raw::<f64>())?,
            })
        })
        .collect::<Result<_, String>>()?;
    let pair = if file.link_exists("pair") {
        let g = group(file, "pair")?;
        Some(PairData {
            model: read_text_attr(&g, "model")?,
            range_factor: read_real_attr(&g, "range_factor")?,
            slots: array(&g, "slots")?,
            owner: array(&g, "owner")?,
            partner: array(&g, "partner")?,
            history: array(&g, "history")?,
        })
    } else {
        None
    };
    let fixes_group = group(file, "fixes")?;
    let fixes = order(&fixes_group, "order")?
        .iter()
        .map(|id| read_fix(&fixes_group, id))
        .collect::<Result<_, String>>()?;
    let deck_group = group(file, "deck")?;
    let mut names = at("deck", deck_group.member_names())?;
    names.sort();
    let deck = names
        .iter()
        .map(|k| {
            let ds = at(k, deck_group.dataset(k))?;
            Ok((read_text_attr(&ds, "name")?, string(&deck_group, k)?))
        })
        .collect::<Result<_, String>>()?;
    Ok(Snapshot {
        units,
        dimension: read_int_attr(file, "dimension")?,
        atom_style: read_text_attr(file, "atom_style")?,
        ntypes: read_int_attr(file, "ntypes")?,
        step: read_int_attr(file, "step")?,
        dt: read_real_attr(file, "dt")?,
        time_origin: read_real_attr(file, "time_origin")?,
        time_origin_step: read_int_attr(file, "time_origin_step")?,
        box_corners,
        boundary: read_text_attr(&b, "boundary")?,
        map_style: read_text_attr(&a, "map")?,
        sort_every: read_int_attr(&a, "sort_every")?,
        sort_binsize: read_real_attr(&a, "sort_binsize")?,
        neighbor: read_neighbor(&group(file, "neighbor")?)?,
        particles: read_particles(&group(file, "particles")?)?,
        groups,
        properties,
        pair,
        fixes,
        deck,
    })
}

fn read_fix(fixes: &Group, id: &str) -> Result<FixData, String> {
    let g = group(fixes, id)?;
    let per_particle = read_int_attr(&g, "per_particle")? != 0;
    let mut state = FixState::new().with_per_particle(per_particle);
    for key in order(&g, "keys")? {
        let ds = at(&key, g.dataset(&key))?;
        let kind = at(&key, ds.dtype().and_then(|t| t.to_descriptor()))?;
        let value = match kind {
            TypeDescriptor::Float(_) => StateValue::Reals(at(&key, ds.read_raw::<f64>())?),
            TypeDescriptor::Integer(_) => StateValue::Integers(at(&key, ds.read_raw::<i64>())?),
            _ => StateValue::Text(string(&g, &key)?),
        };
        state.put(&key, value);
    }
    Ok(FixData {
        id: id.to_string(),
        style: read_text_attr(&g, "style")?,
        state,
    })
}

fn read_neighbor(g: &Group) -> Result<NeighborData, String> {
    Ok(NeighborData {
        skin: read_real_attr(g, "skin")?,
        delay: read_int_attr(g, "delay")?,
        every: read_int_attr(g, "every")?,
        check: read_int_attr(g, "check")? != 0,
        once: read_int_attr(g, "once")? != 0,
        exclude_types: array(g, "exclude_types")?,
        exclude_groups: array(g, "exclude_groups")?,
        x_hold: array(g, "x_hold")?,
        r_hold: array(g, "r_hold")?,
        forced: read_int_attr(g, "forced")? != 0,
        ago: read_int_attr(g, "ago")?,
        cut_neigh_max: read_real_attr(g, "cut_neigh_max")?,
        generation: read_int_attr(g, "generation")?,
        sort_lo_inv: array(g, "sort_bins_lo_inv")?,
        sort_n: array(g, "sort_bins_n")?,
        sort_next: read_int_attr(g, "sort_next")?,
    })
}

fn read_particles(g: &Group) -> Result<ParticleData, String> {
    let props = group(g, "properties")?;
    let columns = order(&props, "order")?
        .iter()
        .map(|name| {
            let ds = at(name, props.dataset(name))?;
            Ok(ColumnData {
                name: name.clone(),
                width: read_int_attr(&ds, "width")?.max(0) as usize,
                values: at(name, ds.read_raw::<f64>())?,
                defaults: read_reals_attr(&ds, "defaults")?,
            })
        })
        .collect::<Result<_, String>>()?;
    Ok(ParticleData {
        id: array(g, "id")?,
        kind: array(g, "type")?,
        mask: array(g, "mask")?,
        x: array(g, "x")?,
        v: array(g, "v")?,
        f: array(g, "f")?,
        omega: array(g, "omega")?,
        torque: array(g, "torque")?,
        radius: array(g, "radius")?,
        density: array(g, "density")?,
        mass: array(g, "mass")?,
        image: array(g, "image")?,
        max_id: read_int_attr(g, "max_id")?,
        columns,
    })
}
