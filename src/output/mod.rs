//! Everything wetdem writes: the screen and log streams (here), thermo, dumps and restarts.

pub mod console;
pub mod dump;
pub mod restart;
pub mod thermo;
