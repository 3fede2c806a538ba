//! A hint to start bringing memory into the cache before it is read: the learner's
//! tables are megabytes read at scattered places, and a miss it can announce early costs
//! less than one it waits on.

/// Ask for the cache lines of `value`'s first `bytes` bytes (at most 192).
#[inline(always)]
pub fn prefetch<T: ?Sized>(value: &T, bytes: usize) {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::{_MM_HINT_T0, _mm_prefetch};
        let p = (value as *const T).cast::<i8>();
        let mut at = 0;
        while at < bytes.min(192) {
            // SAFETY: a prefetch is a hint; it reads nothing and faults on no address.
            unsafe { _mm_prefetch::<_MM_HINT_T0>(p.wrapping_add(at)) };
            at += 64;
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = (value, bytes);
}
