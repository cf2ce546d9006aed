//! Ours against a baseline, timed in alternation.
//!
//! criterion measures one function after another, each for a few seconds; on this
//! machine (2 shared cores) the speed drifts by 10–30 % from one such window to the
//! next, so two medians measured seconds apart do not give a reliable ratio at the
//! 10 % level. Here one criterion function runs the baseline and ours one after the
//! other at every iteration (swapping the order every time), reports our time to
//! criterion, and keeps the ratio of the two for every batch criterion asks for; the
//! median of those ratios is printed when the function is done. Both sides see the same
//! machine at the same moment.

use criterion::BenchmarkGroup;
use criterion::measurement::WallTime;
use std::cell::RefCell;
use std::hint::black_box;
use std::time::{Duration, Instant};

/// Registers `name` in `g`: `ours` timed (what criterion reports), `baseline` run in
/// alternation with it; prints `median [quartiles]` of ours/baseline over the batches.
pub fn interleaved<R>(
    g: &mut BenchmarkGroup<'_, WallTime>,
    name: &str,
    ours: impl Fn() -> R,
    baseline: impl Fn() -> R,
) {
    let ratios = RefCell::new(Vec::new());
    g.bench_function(name, |b| {
        b.iter_custom(|iters| {
            let (mut to, mut tb) = (Duration::ZERO, Duration::ZERO);
            for i in 0..iters {
                for ours_now in [i % 2 == 0, i % 2 != 0] {
                    let start = Instant::now();
                    if ours_now {
                        black_box(ours());
                        to += start.elapsed();
                    } else {
                        black_box(baseline());
                        tb += start.elapsed();
                    }
                }
            }
            ratios
                .borrow_mut()
                .push(to.as_secs_f64() / tb.as_secs_f64());
            to
        })
    });
    let mut r = ratios.into_inner();
    if r.is_empty() {
        return; // filtered out
    }
    r.sort_by(f64::total_cmp);
    let q = |p: f64| r[((r.len() - 1) as f64 * p).round() as usize];
    eprintln!(
        "{name}: ours / baseline, interleaved: median {:.3} [quartiles {:.3}, {:.3}] over {} batches",
        q(0.5),
        q(0.25),
        q(0.75),
        r.len()
    );
}
