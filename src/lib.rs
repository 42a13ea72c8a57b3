//! wetdem: a discrete element simulator for wet granular matter that runs LIGGGHTS-style
//! input decks.
//!
//! The flow of a run, one module per stage:
//! deck text -> [`deck`] (words, substitution, variables, expressions, diagnostics)
//! -> [`registry`] (name -> constructor per kind) -> [`commands`] -> [`engine`] state
//! -> [`output`] (screen, log, thermo, dumps). [`session`] drives the deck through them.

pub mod cli;
pub mod commands;
pub mod computes;
pub mod contact;
pub mod deck;
pub mod engine;
pub mod evaporation;
pub mod fixes;
#[cfg(target_os = "linux")]
pub mod huge_pages;
pub mod liquid;
pub mod output;
pub mod regions;
pub mod registry;
pub mod session;
pub mod stop;

/// Large blocks on transparent huge pages ([`huge_pages`]).
#[cfg(target_os = "linux")]
#[global_allocator]
static ALLOCATOR: huge_pages::HugePages = huge_pages::HugePages;
