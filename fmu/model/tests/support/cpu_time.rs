//! Thread CPU time for the benchmarks: on a machine shared with other work, the time the
//! thread waits to be scheduled does not count.

use std::time::Duration;

/// CPU time this thread has used.
pub fn thread_cpu_time() -> Duration {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime only writes the timespec it is given.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    Duration::new(ts.tv_sec as u64, ts.tv_nsec as u32)
}

/// The CPU time `f` takes.
pub fn cpu_time_of(f: impl FnOnce()) -> Duration {
    let begin = thread_cpu_time();
    f();
    thread_cpu_time() - begin
}
