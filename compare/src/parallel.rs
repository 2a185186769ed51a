//! Work spread over rayon's pool with the results in item order, so the
//! outputs are the same whatever the scheduling. A leaf.

/// Apply `f` to every item on rayon's pool; results in item order
/// (deterministic whatever the scheduling).
pub fn parallel_map<T: Sync, R: Send>(
    items: &[T],
    f: impl Fn(usize, &T) -> R + Sync + Send,
) -> Vec<R> {
    use rayon::prelude::*;
    items.par_iter().enumerate().map(|(i, x)| f(i, x)).collect()
}
