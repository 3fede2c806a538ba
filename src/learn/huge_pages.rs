//! The learner's big tables are read at scattered places, a few megabytes apart: in 4 KB
//! pages nearly every read also misses the address-translation cache. Where the system
//! lets a program ask for it (Linux's transparent huge pages, `madvise` mode), their
//! memory is backed by 2 MB pages instead. Only speed depends on it: the same bytes are
//! read and written either way.

/// A vector of `n` copies of `value`, its memory asked for in huge pages before it is
/// first written (pages already written stay as they are).
pub fn filled<T: Clone>(n: usize, value: T) -> Vec<T> {
    let mut v = Vec::with_capacity(n);
    advise(&v);
    v.resize(n, value);
    v
}

/// Push `value`, moving to a buffer twice as large when `v` is full: asked for in huge
/// pages before the old contents are copied in, so that all of it can be.
pub fn push<T: Copy>(v: &mut Vec<T>, value: T) {
    if v.len() == v.capacity() {
        let mut grown = Vec::with_capacity((v.capacity() * 2).max(64));
        advise(&grown);
        grown.extend_from_slice(v);
        *v = grown;
    }
    v.push(value);
}

/// Ask for `v`'s buffer, as far as it is not yet written, to be backed by huge pages.
fn advise<T>(v: &Vec<T>) {
    #[cfg(target_os = "linux")]
    {
        const PAGE: usize = 4096;
        let start = v.as_ptr() as usize;
        let end = start + v.capacity() * size_of::<T>();
        // Only whole 2 MB pages can be huge: a buffer smaller than two gains nothing.
        let (from, to) = (start.next_multiple_of(PAGE), end / PAGE * PAGE);
        if to >= from + (4 << 20) {
            // SAFETY: the range lies inside `v`'s allocation; the advice changes how its
            // pages are backed, never their contents. A refusal (an old kernel, huge
            // pages turned off) leaves ordinary pages, which is fine.
            unsafe { libc::madvise(from as *mut libc::c_void, to - from, libc::MADV_HUGEPAGE) };
        }
    }
    #[cfg(not(target_os = "linux"))]
    let _ = v;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vectors_hold_what_was_put_in_across_growth() {
        let mut v: Vec<u64> = Vec::new();
        for i in 0..700_000u64 {
            push(&mut v, i * 3);
        }
        assert!(v.iter().enumerate().all(|(i, &x)| x == i as u64 * 3));
        let f = filled(1 << 20, u32::MAX);
        assert_eq!(f.len(), 1 << 20);
        assert!(f.iter().all(|&x| x == u32::MAX));
    }
}
