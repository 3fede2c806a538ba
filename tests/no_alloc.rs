//! `World::step` and `World::observe` allocate nothing once a world is warmed up. The
//! counting allocator below counts only the allocations of the thread that measures, so
//! the test harness's own threads (output capture, timers) cannot make it fail.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::Arc;

use mario_pca::engine::generator::{GenParams, generate};
use mario_pca::engine::{Observation, World, WorldConfig};
use mario_pca::learn::demonstrators::{RandomButtons, RunRight};

struct Counting;

thread_local! {
    // Const-initialised, so reading them never allocates (which would recurse).
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

/// One more allocation on this thread. `try_with`, because the allocator also serves
/// threads that are being torn down.
fn count() {
    let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
}

/// The allocations this thread has made so far.
fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(ptr, layout, size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn stepping_and_observing_do_not_allocate() {
    let mut steps = 0u64;
    let mut allocated = 0;
    let mut obs = Observation::default();
    for seed in 0..40u64 {
        // Difficulties 0..=4 bring every creature, cannons and gaps.
        let difficulty = (seed % 5) as u32;
        let level = generate(&GenParams {
            seed,
            difficulty,
            ..GenParams::default()
        });
        let config = WorldConfig {
            difficulty,
            ..WorldConfig::default()
        };
        let mut world = World::new(Arc::new(level), &config);
        let mut right = RunRight::new();
        let mut random = RandomButtons::new(seed);
        let mut tick = 0;
        while !world.is_over() {
            let keys = if seed % 2 == 0 {
                right.act()
            } else {
                random.act()
            };
            let before = allocations();
            world.step(keys);
            world.observe(&mut obs);
            let after = allocations();
            // The first ticks may size the reusable buffers.
            if tick >= 50 {
                allocated += after - before;
                steps += 1;
            }
            tick += 1;
        }
    }
    assert!(
        steps > 10_000,
        "only {steps} steady-state steps were measured"
    );
    assert_eq!(allocated, 0, "{allocated} allocations in {steps} steps");
}
