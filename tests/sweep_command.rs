//! placeholder, replaced by the sweep end-to-end tests
