//! Rollouts spread over a thread pool one at a time.

use rayon::prelude::*;

/// `f` of every item on `pool`, in the items' order; each item is its own task.
///
/// Why one item per task: rayon's adaptive splitting stops at chunks of several items that
/// one thread then runs in sequence, and no other thread can take an item out of a chunk
/// already begun. A rollout lasts tens of milliseconds, a fall ends one early, and a vCPU
/// shared with the host can stall for longer than that, so a generation would wait for the
/// rest of a slow thread's chunk while the other thread idles. One task per item lets the idle
/// thread take every item not yet started; the task overhead is microseconds against a rollout.
/// Results do not depend on it: each item's value is computed alone and kept in order.
pub fn map_each<T: Sync, R: Send>(pool: &rayon::ThreadPool, items: &[T], f: impl Fn(&T) -> R + Sync + Send) -> Vec<R> {
    pool.install(|| items.par_iter().with_max_len(1).map(f).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};
    use std::time::{Duration, Instant};

    /// While one thread is held up on the first item, the other thread runs all the others,
    /// including the first item's neighbours (which rayon's default chunking would leave
    /// queued behind it); the results come back in the items' order.
    #[test]
    fn an_idle_thread_takes_every_item_not_yet_started() {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(2).build().unwrap();
        let items: Vec<usize> = (0..16).collect();
        let done = AtomicUsize::new(0);
        let out = map_each(&pool, &items, |&i| {
            if i == 0 {
                let t0 = Instant::now();
                while done.load(Ordering::SeqCst) < items.len() - 1 && t0.elapsed() < Duration::from_secs(5) {
                    std::thread::sleep(Duration::from_millis(1));
                }
                return (i, done.load(Ordering::SeqCst));
            }
            done.fetch_add(1, Ordering::SeqCst);
            (i, 0)
        });
        assert_eq!(out.iter().map(|o| o.0).collect::<Vec<_>>(), items, "results in the items' order");
        assert_eq!(out[0].1, items.len() - 1, "the other thread finished the other items while the first was held");
    }
}
