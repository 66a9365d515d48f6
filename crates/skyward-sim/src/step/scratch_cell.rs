//! The cell a running [`crate::Simulation`] keeps its scratch in ([`ScratchCell`]): taken out
//! for a call and put back, not copied, so the scratch may own storage
//! ([`crate::ModelScratch`]) and the measurements (`&self`) fill it too.

use std::cell::Cell;

/// A [`Cell`] for a `Default` scratch, with `Clone` and `Debug` (which take the value out
/// and put it back).
#[derive(Default)]
pub struct ScratchCell<T>(Cell<T>);

impl<T: Default> ScratchCell<T> {
    /// Takes the scratch out (leaving a default one) for a call.
    #[inline(always)]
    pub fn take(&self) -> T {
        self.0.take()
    }

    /// Puts the scratch back.
    #[inline(always)]
    pub fn set(&self, value: T) {
        self.0.set(value);
    }
}

impl<T: Default + Clone> Clone for ScratchCell<T> {
    fn clone(&self) -> Self {
        let v = self.take();
        let c = v.clone();
        self.set(v);
        Self(Cell::new(c))
    }
}

impl<T: Default + core::fmt::Debug> core::fmt::Debug for ScratchCell<T> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let v = self.take();
        let r = f.debug_tuple("ScratchCell").field(&v).finish();
        self.set(v);
        r
    }
}
