//! placeholder, replaced by the real-run label tests
