//! The process's allocator: the system's (glibc's `malloc`), which asks the kernel to back
//! every block of [`HUGE_PAGE`] bytes or more with transparent huge pages
//! (`madvise(MADV_HUGEPAGE)`, Linux's "madvise" mode of
//! /sys/kernel/mm/transparent_hugepage/enabled, the default of Debian's kernels).
//!
//! Why: a contact pass reads each partner's columns (positions, velocities, spins, radii,
//! masses, forces, torques) at scattered places up to two sorting bins ahead of its row;
//! with 4 KiB pages a dense bed of 1M particles touches about 700 pages per column window,
//! more than the first-level TLB holds. With 2 MiB pages the loop runs 4-5 % faster at 1M
//! particles (dense bench deck, one thread; docs/performance.md, round of 2026-12-24).
//! Smaller blocks stay as they are: a huge page would not fit in them.
//!
//! This is the crate's only unsafe code: an allocator is an `unsafe` trait, and `madvise`
//! a system call the standard library does not wrap. The advice changes no byte of memory
//! and cannot fail in a way that matters: on a kernel without transparent huge pages (or
//! with them set to "never") it is refused or ignored, and the blocks stay on 4 KiB pages.
#![allow(unsafe_code)]

use std::alloc::{GlobalAlloc, Layout, System};

/// The size of a transparent huge page on x86-64 and of the smallest block advised (B).
pub const HUGE_PAGE: usize = 2 << 20;

/// The size of a base page (B): the advice covers the whole base pages inside a block.
const PAGE: usize = 4096;

/// The system allocator with huge-page advice for large blocks.
pub struct HugePages;

impl HugePages {
    /// Advises the whole base pages of the `len` bytes at `at` for huge pages, if the block
    /// is large enough; the result is ignored (see the module's documentation).
    fn advise(at: *mut u8, len: usize) {
        if at.is_null() || len < HUGE_PAGE {
            return;
        }
        let start = (at as usize).next_multiple_of(PAGE);
        let end = (at as usize + len) / PAGE * PAGE;
        if end > start {
            // SAFETY: the range lies inside the block just allocated, which this process
            // owns; MADV_HUGEPAGE only sets a flag on its mapping and changes no contents.
            unsafe {
                libc::madvise(start as *mut libc::c_void, end - start, libc::MADV_HUGEPAGE);
            }
        }
    }
}

// SAFETY: every method hands the request to `System` unchanged and returns its result;
// the advice in between neither moves nor changes the block.
unsafe impl GlobalAlloc for HugePages {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's contract for `alloc`, passed on.
        let at = unsafe { System.alloc(layout) };
        Self::advise(at, layout.size());
        at
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's contract for `alloc_zeroed`, passed on.
        let at = unsafe { System.alloc_zeroed(layout) };
        Self::advise(at, layout.size());
        at
    }

    unsafe fn dealloc(&self, at: *mut u8, layout: Layout) {
        // SAFETY: the caller's contract for `dealloc`, passed on.
        unsafe { System.dealloc(at, layout) }
    }

    unsafe fn realloc(&self, at: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: the caller's contract for `realloc`, passed on.
        let moved = unsafe { System.realloc(at, layout, new_size) };
        Self::advise(moved, new_size);
        moved
    }
}

#[cfg(test)]
mod tests {
    use super::HUGE_PAGE;

    /// The flags of the mapping of /proc/self/smaps that holds address `at`.
    fn mapping_flags(at: usize) -> Option<String> {
        let smaps = std::fs::read_to_string("/proc/self/smaps").ok()?;
        let mut inside = false;
        for line in smaps.lines() {
            let range = line.split_whitespace().next().unwrap_or("");
            if let Some((lo, hi)) = range.split_once('-') {
                if let (Ok(lo), Ok(hi)) =
                    (usize::from_str_radix(lo, 16), usize::from_str_radix(hi, 16))
                {
                    inside = (lo..hi).contains(&at);
                    continue;
                }
            }
            if inside {
                if let Some(flags) = line.strip_prefix("VmFlags:") {
                    return Some(flags.trim().to_string());
                }
            }
        }
        None
    }

    /// A column of 4 MiB (this test binary uses the crate's allocator) lies in a mapping
    /// advised for huge pages: `hg` in its VmFlags, which MADV_HUGEPAGE sets whatever the
    /// system's huge-page mode, on any kernel built with transparent huge pages (the
    /// others refuse the advice, and have no /sys/kernel/mm/transparent_hugepage).
    #[test]
    fn large_blocks_are_advised_for_huge_pages() {
        if !std::path::Path::new("/sys/kernel/mm/transparent_hugepage").exists() {
            eprintln!("skipped: this kernel has no transparent huge pages");
            return;
        }
        let large = vec![0.0f64; 2 * HUGE_PAGE / 8];
        let flags = mapping_flags(large.as_ptr() as usize + HUGE_PAGE).expect("mapped");
        assert!(
            flags.split_whitespace().any(|f| f == "hg"),
            "mapping flags: {flags}"
        );
    }
}
