//! What formulas (variables, thermo) ask of the engine: per-particle values, group functions,
//! compute and fix outputs.

use super::particles::Vec3;
use super::Simulation;

/// Per-particle quantities a formula may name (variable.html "atom value/vector").
const ATOM_VECTORS: &[&str] = &[
    "id", "mass", "type", "x", "y", "z", "vx", "vy", "vz", "fx", "fy", "fz", "omegax", "omegay",
    "omegaz", "tqx", "tqy", "tqz", "r", "radius", "density",
];

impl Simulation {
    /// Particle i's value of an atom vector (`x`, `vz`, `mass`, `r`, ...).
    pub fn atom_vector(&self, name: &str, i: usize) -> Result<f64, String> {
        let p = &self.particles;
        if i >= p.len() {
            return Err(format!("particle index {i} out of range"));
        }
        let v = |w: &Vec3, d: usize| w[d];
        Ok(match name {
            "id" => p.id[i] as f64,
            "mass" => p.mass[i],
            "type" => p.kind[i] as f64,
            "x" => v(&p.x[i], 0),
            "y" => v(&p.x[i], 1),
            "z" => v(&p.x[i], 2),
            "vx" => v(&p.v[i], 0),
            "vy" => v(&p.v[i], 1),
            "vz" => v(&p.v[i], 2),
            "fx" => v(&p.f[i], 0),
            "fy" => v(&p.f[i], 1),
            "fz" => v(&p.f[i], 2),
            "omegax" => v(&p.omega[i], 0),
            "omegay" => v(&p.omega[i], 1),
            "omegaz" => v(&p.omega[i], 2),
            "tqx" => v(&p.torque[i], 0),
            "tqy" => v(&p.torque[i], 1),
            "tqz" => v(&p.torque[i], 2),
            "r" | "radius" => p.radius[i],
            "density" => p.density[i],
            _ => {
                return Err(format!(
                    "unknown atom value '{name}'{}",
                    crate::deck::suggest::did_you_mean(name, ATOM_VECTORS.iter().copied())
                ))
            }
        })
    }

    /// The atom value of the particle with ID `id` (`x[3]`).
    pub fn atom_value(&self, name: &str, id: i64) -> Result<f64, String> {
        let i = self
            .particles
            .index_of(id)
            .ok_or_else(|| format!("{name}[{id}]: there is no particle with ID {id}"))?;
        self.atom_vector(name, i)
    }

    /// Position of particle i unwrapped across periodic boundaries: `x + image * L` per
    /// component (box length L).
    pub fn unwrapped(&self, i: usize) -> Vec3 {
        let p = &self.particles;
        match &self.domain {
            Some(d) => d.unwrap(&p.x[i], &p.image[i]),
            None => p.x[i],
        }
    }

    /// A group function (`count(all)`, `mass(g)`, `xcm(g,x)`, `vcm(g,z)`, `fcm(g,y)`,
    /// `bound(g,zmax)`, `ke(g)`, `gyration(g)`), optionally restricted to a region given as
    /// the last argument (variable.html "group functions").
    pub fn group_function(&self, name: &str, args: &[&str]) -> Result<f64, String> {
        let group = *args
            .first()
            .ok_or_else(|| format!("{name}() needs a group"))?;
        let bit = self
            .groups
            .bit(group)
            .ok_or_else(|| format!("{name}({group}): group '{group}' does not exist"))?;
        let takes_dim = matches!(
            name,
            "xcm" | "vcm" | "fcm" | "bound" | "angmom" | "torque" | "omega" | "inertia"
        );
        let region_at = if takes_dim { 2 } else { 1 };
        let region = match args.get(region_at) {
            Some(id) => Some(
                self.regions
                    .get(*id)
                    .ok_or_else(|| format!("{name}(): region '{id}' does not exist"))?,
            ),
            None => None,
        };
        if args.len() > region_at + 1 {
            return Err(format!(
                "{name}() takes at most {} arguments",
                region_at + 1
            ));
        }
        let p = &self.particles;
        let members: Vec<usize> = (0..p.len())
            .filter(|&i| p.mask[i] & bit != 0)
            .filter(|&i| region.is_none_or(|r| r.contains(&p.x[i])))
            .collect();
        let dim = |arg: Option<&&str>| -> Result<usize, String> {
            match arg.copied() {
                Some("x") => Ok(0),
                Some("y") => Ok(1),
                Some("z") => Ok(2),
                other => Err(format!("{name}(): expected x, y or z, found {other:?}")),
            }
        };
        let mass = members.iter().fold(0.0, |a, &i| a + p.mass[i]);
        let weighted = |f: &dyn Fn(usize) -> f64| -> f64 {
            if mass > 0.0 {
                members.iter().map(|&i| p.mass[i] * f(i)).sum::<f64>() / mass
            } else {
                0.0
            }
        };
        match name {
            "count" => Ok(members.len() as f64),
            "mass" => Ok(mass),
            "xcm" => {
                let d = dim(args.get(1))?;
                Ok(weighted(&|i| self.unwrapped(i)[d]))
            }
            "vcm" => {
                let d = dim(args.get(1))?;
                Ok(weighted(&|i| p.v[i][d]))
            }
            "fcm" => {
                let d = dim(args.get(1))?;
                Ok(members.iter().fold(0.0, |a, &i| a + p.f[i][d]))
            }
            "bound" => {
                let which = args.get(1).copied().unwrap_or("");
                let (d, max) = match which {
                    "xmin" => (0, false),
                    "xmax" => (0, true),
                    "ymin" => (1, false),
                    "ymax" => (1, true),
                    "zmin" => (2, false),
                    "zmax" => (2, true),
                    _ => {
                        return Err(format!(
                            "bound(): expected xmin, xmax, ..., zmax, found '{which}'"
                        ))
                    }
                };
                // An empty group gives LIGGGHTS's BIG: zmax of no particles is -1e20.
                let values = members.iter().map(|&i| p.x[i][d]);
                Ok(if max {
                    values.fold(-1.0e20, f64::max)
                } else {
                    values.fold(1.0e20, f64::min)
                })
            }
            "ke" => {
                let sum = members
                    .iter()
                    .fold(0.0, |a, &i| a + p.mass[i] * p.v[i].norm_squared());
                Ok(0.5 * sum)
            }
            "gyration" => {
                if mass == 0.0 {
                    return Ok(0.0);
                }
                let cm = Vec3::new(
                    weighted(&|i| self.unwrapped(i).x),
                    weighted(&|i| self.unwrapped(i).y),
                    weighted(&|i| self.unwrapped(i).z),
                );
                Ok(weighted(&|i| (self.unwrapped(i) - cm).norm_squared()).sqrt())
            }
            _ => Err(format!("not supported yet: group function {name}()")),
        }
    }

    /// `c_ID` (index None) or `c_ID[i]`: the global scalar or vector element, or else (with
    /// an index) the per-atom value of the particle with ID i, as LIGGGHTS reads `c_ID[i]`
    /// of a per-atom compute.
    pub fn compute_value(&self, id: &str, index: Option<usize>) -> Result<f64, String> {
        let compute = self.find_compute(id)?;
        if !compute.variables().is_empty() {
            return Err(format!(
                "compute {id} ({}) reads atom-style variables; only formulas and thermo output \
                 can evaluate it",
                compute.style()
            ));
        }
        self.compute_value_with(id, index, &[])
    }

    /// [`Self::compute_value`] for a compute that reads atom-style variables, given their
    /// per-particle values.
    pub fn compute_value_with(
        &self,
        id: &str,
        index: Option<usize>,
        values: &[Vec<f64>],
    ) -> Result<f64, String> {
        let compute = self.find_compute(id)?;
        if let Some(v) = compute.global_with(self, index, values) {
            return Ok(v);
        }
        match index {
            None => Err(format!(
                "compute {id} ({}) has no global scalar",
                compute.style()
            )),
            Some(i) => self.compute_atom_value(id, None, i as i64).map_err(|_| {
                format!(
                    "compute {id} ({}) has no global vector element {i} and no per-atom value \
                     for atom ID {i}",
                    compute.style()
                )
            }),
        }
    }

    /// `c_ID[I]` / `c_ID[I][J]` of a per-atom compute: the value (column J, 1-based) of the
    /// particle with atom ID I.
    pub fn compute_atom_value(
        &self,
        id: &str,
        column: Option<usize>,
        atom_id: i64,
    ) -> Result<f64, String> {
        let compute = self.find_compute(id)?;
        let values = compute.per_atom(self, column).ok_or_else(|| match column {
            Some(j) => format!(
                "compute {id} ({}) has no per-atom column {j}",
                compute.style()
            ),
            None => format!("compute {id} ({}) has no per-atom vector", compute.style()),
        })?;
        let i = self
            .particles
            .index_of(atom_id)
            .ok_or_else(|| format!("c_{id}[{atom_id}]: there is no particle with ID {atom_id}"))?;
        Ok(values[i])
    }

    /// Compute `id`, or the error that names the closest ID.
    pub(crate) fn find_compute(&self, id: &str) -> Result<&dyn crate::computes::Compute, String> {
        self.computes.get(id).map(|c| c.as_ref()).ok_or_else(|| {
            format!(
                "compute ID '{id}' does not exist{}",
                crate::deck::suggest::did_you_mean(id, self.computes.keys().map(String::as_str))
            )
        })
    }

    /// Fix `id`, or the error that names the closest ID.
    pub(crate) fn find_fix(&self, id: &str) -> Result<&dyn super::fix::Fix, String> {
        let fix = self.fixes.iter().find(|f| f.id() == id).ok_or_else(|| {
            format!(
                "fix ID '{id}' does not exist{}",
                crate::deck::suggest::did_you_mean(id, self.fixes.iter().map(|f| f.id()))
            )
        })?;
        Ok(fix.as_ref())
    }

    /// `ID.NAME`: the named value `NAME` of fix `ID` ([`super::fix::Fix::named_value`]).
    pub fn fix_named_value(&self, id: &str, name: &str) -> Result<f64, String> {
        let fix = self.find_fix(id)?;
        fix.named_value(&self.particles, name)
            .ok_or_else(|| format!("fix {id} ({}) has no value named '{name}'", fix.style()))
    }

    /// `f_ID` (index None) or `f_ID[i]`.
    pub fn fix_value(&self, id: &str, index: Option<usize>) -> Result<f64, String> {
        let fix = self.find_fix(id)?;
        let value = match index {
            None => fix.scalar(&self.particles),
            Some(i) => fix.vector(&self.particles, i),
        };
        value.ok_or_else(|| match index {
            None => format!("fix {id} ({}) has no global scalar", fix.style()),
            Some(i) => format!(
                "fix {id} ({}) has no global vector element {i}",
                fix.style()
            ),
        })
    }

    /// The per-particle property that `f_NAME` (index None or `[0]`) or `f_NAME[k]` names,
    /// and the component meant. LIGGGHTS's convention (observed with `fix property/atom`):
    /// a scalar property is `f_NAME` or `f_NAME[0]` (`f_Temp[0]`); a vector property's
    /// components are `f_NAME[1]` ... `f_NAME[width]` (`f_directionalHeatFlux[3]` is z);
    /// `f_NAME[k>=1]` of a scalar and `f_NAME` of a vector are errors.
    pub fn per_atom_property(
        &self,
        id: &str,
        index: Option<usize>,
    ) -> Result<(&super::particles::Column, usize), String> {
        let name = self.property_name(id);
        let column = self.particles.properties.get(name).ok_or_else(|| {
            format!(
                "f_{id}: no per-particle property '{id}' exists{}",
                crate::deck::suggest::did_you_mean(id, self.particles.properties.names())
            )
        })?;
        let w = column.width;
        match index.unwrap_or(0) {
            0 if w == 1 => Ok((column, 0)),
            0 => Err(format!(
                "f_{id} has {w} components per particle: name one as f_{id}[1] .. f_{id}[{w}] \
                 (LIGGGHTS 3.8 numbers them from 1, although its manual writes [0] .. [{}])",
                w - 1
            )),
            _ if w == 1 => Err(format!(
                "f_{id} has one value per particle: write f_{id} or f_{id}[0]"
            )),
            k if k <= w => Ok((column, k - 1)),
            k => Err(format!(
                "f_{id}[{k}]: the property has {w} components, numbered from 1"
            )),
        }
    }

    /// The per-particle property `f_ID` reads: the property NAME of a
    /// `fix ID group property/atom NAME ...`, else the property called `id` (those created by
    /// other fixes, e.g. `Temp` of heat/gran).
    pub fn property_name<'a>(&'a self, id: &'a str) -> &'a str {
        self.fixes
            .iter()
            .filter(|f| f.id() == id)
            .find_map(|f| {
                f.as_any()?
                    .downcast_ref::<crate::fixes::property_atom::PropertyAtom>()
            })
            .map_or(id, |fix| fix.name.as_str())
    }

    /// Particle i's value of `f_NAME` / `f_NAME[k]` (see [`Self::per_atom_property`]).
    pub fn fix_per_atom(&self, id: &str, index: Option<usize>, i: usize) -> Result<f64, String> {
        let (column, k) = self.per_atom_property(id, index)?;
        Ok(column.values[i * column.width + k])
    }
}
