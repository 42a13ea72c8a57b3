//! Heat conduction between particles (`fix heat/gran/conduction`, alias `heat/gran`) and
//! between particles and primitive walls held at a temperature (`fix wall/gran ...
//! temperature T`); docs/heat.md for users, docs/dev/liggghts-behaviour.md section 16 for
//! LIGGGHTS's order of operations.
//!
//! * [`conduction`]: the contact law (contact area, heat transfer coefficient).
//! * [`heat_gran`]: the fix; it owns the per-particle columns `Temp`, `heatFlux`,
//!   `heatSource`, `directionalHeatFlux` and integrates the temperatures.
//! * [`wall`]: the wall side, called by `fix wall/gran` after its forces.
//!
//! Per-particle columns exist only when `fix heat/gran` is in the deck; a deck without it
//! runs no heat code at all.

pub mod conduction;
pub mod heat_gran;
pub mod wall;

pub use heat_gran::{new_alias, new_conduction, USAGE};

/// The per-particle temperature column (K).
pub const TEMP: &str = "Temp";
/// The per-particle heat flow column (W): the sum of the conductive flows into the
/// particle in the current step.
pub const HEAT_FLUX: &str = "heatFlux";
/// The per-particle heat source column (W), set by the user, never reset.
pub const HEAT_SOURCE: &str = "heatSource";
/// The per-particle directional heat flux (W m), three components.
pub const DIRECTIONAL_HEAT_FLUX: &str = "directionalHeatFlux";
/// `store_contact_data yes`: mean contact area of the particle's conducting contacts (m²).
pub const CONTACT_AREA: &str = "contactAreaConduction";
/// `store_contact_data yes`: number of conducting particle-particle contacts.
pub const CONTACT_COUNT: &str = "nContactsConduction";
/// `store_contact_data yes`: heat transfer coefficient of the last wall contact (W/K).
pub const WALL_COEFFICIENT: &str = "wallHeattransferCoeff";
/// `store_contact_data yes`: created and zeroed every step, never written (as in LIGGGHTS
/// 3.8).
pub const WALL_TEMP: &str = "wallTemp";
