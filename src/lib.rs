//! Root package of the workspace: it owns the cross-crate verification suite in `tests/`.
