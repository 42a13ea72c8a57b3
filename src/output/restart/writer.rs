//! Writes a [`Snapshot`] as an HDF5 file (layout in [`super`]), to `FILE.tmp` first and
//! renamed to `FILE` once complete and closed, so that a reader never sees half a snapshot
//! under the final name.

use super::snapshot::{units_name, Snapshot};
use super::{FORMAT, FORMAT_VERSION};
use crate::engine::fix::StateValue;
use hdf5::types::VarLenUnicode;
use hdf5::{Group, Location};
use std::path::Path;

fn text(value: &str) -> hdf5::Result<VarLenUnicode> {
    value
        .parse::<VarLenUnicode>()
        .map_err(|e| hdf5::Error::from(format!("cannot store text: {e}")))
}

fn attr_text(loc: &Location, name: &str, value: &str) -> hdf5::Result<()> {
    loc.new_attr::<VarLenUnicode>()
        .create(name)?
        .write_scalar(&text(value)?)
}

fn attr_real(loc: &Location, name: &str, value: f64) -> hdf5::Result<()> {
    loc.new_attr::<f64>().create(name)?.write_scalar(&value)
}

fn attr_int(loc: &Location, name: &str, value: i64) -> hdf5::Result<()> {
    loc.new_attr::<i64>().create(name)?.write_scalar(&value)
}

fn attr_reals(loc: &Location, name: &str, values: &[f64]) -> hdf5::Result<()> {
    loc.new_attr::<f64>()
        .shape([values.len()])
        .create(name)?
        .write_raw(values)
}

/// A dataset of `values.len() / width` rows of `width` (1: a plain array).
fn array<T: hdf5::H5Type>(g: &Group, name: &str, values: &[T], width: usize) -> hdf5::Result<()> {
    let shape = if width == 1 {
        vec![values.len()]
    } else {
        vec![values.len() / width, width]
    };
    g.new_dataset::<T>()
        .shape(shape)
        .create(name)?
        .write_raw(values)
}

fn string(g: &Group, name: &str, value: &str) -> hdf5::Result<hdf5::Dataset> {
    let ds = g.new_dataset::<VarLenUnicode>().create(name)?;
    ds.write_scalar(&text(value)?)?;
    Ok(ds)
}

/// Writes `snapshot` to `path` atomically (through `path.tmp`).
pub fn write(snapshot: &Snapshot, path: &str) -> Result<(), String> {
    let tmp = format!("{path}.tmp");
    if let Some(dir) = Path::new(path).parent() {
        if !dir.as_os_str().is_empty() {
            std::fs::create_dir_all(dir)
                .map_err(|e| format!("cannot create the folder of '{path}': {e}"))?;
        }
    }
    let result = write_file(snapshot, &tmp)
        .map_err(|e| format!("cannot write restart file '{path}': {e}"))
        .and_then(|()| {
            std::fs::rename(&tmp, path)
                .map_err(|e| format!("cannot rename '{tmp}' to '{path}': {e}"))
        });
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

fn write_file(s: &Snapshot, path: &str) -> hdf5::Result<()> {
    let file = hdf5::File::create(path)?;
    attr_text(&file, "format", FORMAT)?;
    attr_int(&file, "format_version", FORMAT_VERSION)?;
    attr_text(
        &file,
        "creator",
        concat!("wetdem ", env!("CARGO_PKG_VERSION")),
    )?;
    attr_text(&file, "units", units_name(s.units))?;
    attr_int(&file, "dimension", s.dimension)?;
    attr_text(&file, "atom_style", &s.atom_style)?;
    attr_int(&file, "ntypes", s.ntypes)?;
    attr_int(&file, "step", s.step)?;
    attr_real(&file, "dt", s.dt)?;
    attr_real(&file, "time_origin", s.time_origin)?;
    attr_int(&file, "time_origin_step", s.time_origin_step)?;

    let b = file.create_group("box")?;
    for (k, name) in ["lo", "hi", "initial_lo", "initial_hi"].iter().enumerate() {
        attr_reals(&b, name, &s.box_corners[3 * k..3 * k + 3])?;
    }
    attr_text(&b, "boundary", &s.boundary)?;

    let a = file.create_group("atom_modify")?;
    attr_text(&a, "map", &s.map_style)?;
    attr_int(&a, "sort_every", s.sort_every)?;
    attr_real(&a, "sort_binsize", s.sort_binsize)?;

    write_neighbor(&file.create_group("neighbor")?, s)?;
    write_particles(&file.create_group("particles")?, s)?;

    let names: Vec<VarLenUnicode> = s.groups.iter().map(|g| text(g)).collect::<Result<_, _>>()?;
    file.new_dataset::<VarLenUnicode>()
        .shape([names.len()])
        .create("groups")?
        .write_raw(&names)?;

    let props = file.create_group("global_properties")?;
    for q in &s.properties {
        let ds = props
            .new_dataset::<f64>()
            .shape([q.values.len()])
            .create(q.name.as_str())?;
        ds.write_raw(&q.values)?;
        attr_text(&ds, "fix_id", &q.fix_id)?;
        attr_text(&ds, "style", &q.style)?;
        attr_int(&ds, "size", q.size)?;
    }
    let order: Vec<&str> = s.properties.iter().map(|q| q.name.as_str()).collect();
    attr_text(&props, "order", &order.join(" "))?;

    if let Some(pair) = &s.pair {
        let g = file.create_group("pair")?;
        attr_text(&g, "model", &pair.model)?;
        attr_real(&g, "range_factor", pair.range_factor)?;
        array(&g, "slots", &pair.slots, 1)?;
        array(&g, "owner", &pair.owner, 1)?;
        array(&g, "partner", &pair.partner, 1)?;
        array(&g, "history", &pair.history, pair.slots.len().max(1))?;
    }

    let fixes = file.create_group("fixes")?;
    for fix in &s.fixes {
        let g = fixes.create_group(&fix.id)?;
        attr_text(&g, "style", &fix.style)?;
        attr_int(&g, "per_particle", i64::from(fix.state.per_particle()))?;
        let mut order = Vec::new();
        for (key, value) in fix.state.entries() {
            order.push(key.to_string());
            match value {
                StateValue::Reals(v) => array(&g, key, v, 1)?,
                StateValue::Integers(v) => array(&g, key, v, 1)?,
                StateValue::Text(v) => string(&g, key, v).map(|_| ())?,
            }
        }
        // The key order, which the checksum follows (HDF5 lists members by name).
        attr_text(&g, "keys", &order.join(" "))?;
    }
    let order: Vec<&str> = s.fixes.iter().map(|f| f.id.as_str()).collect();
    attr_text(&fixes, "order", &order.join(" "))?;

    let deck = file.create_group("deck")?;
    for (k, (name, body)) in s.deck.iter().enumerate() {
        let ds = string(&deck, &format!("{k:03}"), body)?;
        attr_text(&ds, "name", name)?;
    }

    // Written last: a file without it was not finished.
    file.new_attr::<u64>()
        .create("checksum")?
        .write_scalar(&s.checksum())?;
    file.flush()?;
    file.close()
}

fn write_neighbor(g: &Group, s: &Snapshot) -> hdf5::Result<()> {
    let n = &s.neighbor;
    attr_real(g, "skin", n.skin)?;
    attr_int(g, "delay", n.delay)?;
    attr_int(g, "every", n.every)?;
    attr_int(g, "check", i64::from(n.check))?;
    attr_int(g, "once", i64::from(n.once))?;
    attr_int(g, "forced", i64::from(n.forced))?;
    attr_int(g, "ago", n.ago)?;
    attr_real(g, "cut_neigh_max", n.cut_neigh_max)?;
    attr_int(g, "generation", n.generation)?;
    attr_int(g, "sort_next", n.sort_next)?;
    array(g, "exclude_types", &n.exclude_types, 2)?;
    array(g, "exclude_groups", &n.exclude_groups, 2)?;
    array(g, "x_hold", &n.x_hold, 3)?;
    array(g, "r_hold", &n.r_hold, 1)?;
    array(g, "sort_bins_lo_inv", &n.sort_lo_inv, 1)?;
    array(g, "sort_bins_n", &n.sort_n, 1)
}

fn write_particles(g: &Group, s: &Snapshot) -> hdf5::Result<()> {
    let p = &s.particles;
    attr_int(g, "count", p.id.len() as i64)?;
    attr_int(g, "max_id", p.max_id)?;
    array(g, "id", &p.id, 1)?;
    array(g, "type", &p.kind, 1)?;
    array(g, "mask", &p.mask, 1)?;
    for (name, v) in [
        ("x", &p.x),
        ("v", &p.v),
        ("f", &p.f),
        ("omega", &p.omega),
        ("torque", &p.torque),
    ] {
        array(g, name, v, 3)?;
    }
    array(g, "radius", &p.radius, 1)?;
    array(g, "density", &p.density, 1)?;
    array(g, "mass", &p.mass, 1)?;
    array(g, "image", &p.image, 3)?;
    let props = g.create_group("properties")?;
    let mut order = Vec::new();
    for c in &p.columns {
        order.push(c.name.clone());
        let ds = props
            .new_dataset::<f64>()
            .shape(if c.width == 1 {
                vec![p.id.len()]
            } else {
                vec![p.id.len(), c.width]
            })
            .create(c.name.as_str())?;
        ds.write_raw(&c.values)?;
        attr_int(&ds, "width", c.width as i64)?;
        attr_reals(&ds, "defaults", &c.defaults)?;
    }
    attr_text(&props, "order", &order.join(" "))
}
