//! Everything wetdem writes: the screen and log streams (here), thermo, dumps and restarts.

pub mod console;
pub mod thermo;
