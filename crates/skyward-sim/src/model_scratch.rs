//! Working storage a vehicle's loads evaluation keeps in the running simulation
//! ([`ModelScratch`]), so that the vehicle itself stays immutable configuration (and `Sync`:
//! one vehicle can fly in many simulations on many threads at once).
//!
//! A model that needs somewhere to put intermediate values without allocating per call (a
//! DAVE-ML model's workspace) stores them here through
//! [`crate::AircraftModel::loads_held_scratch`]; most models need nothing and ignore it. Like
//! every scratch ([`crate::Dynamics::Scratch`]) it never changes a result: a fresh (empty)
//! one gives the same values bit for bit, so a clone starts empty.

use std::any::Any;

/// Type-erased per-simulation storage of one model (empty until the model first uses it).
#[derive(Default)]
pub struct ModelScratch(Option<Box<dyn Any + Send>>);

impl ModelScratch {
    /// The stored `T`, made by `make` first if the scratch is empty or holds another type.
    #[inline]
    pub fn get_or_insert_with<T: Any + Send>(&mut self, make: impl FnOnce() -> T) -> &mut T {
        if !matches!(&self.0, Some(b) if b.is::<T>()) {
            self.0 = Some(Box::new(make()));
        }
        match self.0.as_mut().and_then(|b| b.downcast_mut::<T>()) {
            Some(t) => t,
            // Just stored a `T`.
            None => unreachable!("ModelScratch holds the type just stored"),
        }
    }
}

/// A clone starts empty (scratch never changes a result).
impl Clone for ModelScratch {
    fn clone(&self) -> Self {
        Self(None)
    }
}

impl core::fmt::Debug for ModelScratch {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(if self.0.is_some() {
            "ModelScratch(used)"
        } else {
            "ModelScratch(empty)"
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_one_value_per_type_and_clones_empty() {
        let mut s = ModelScratch::default();
        s.get_or_insert_with(|| vec![1.0_f64, 2.0]).push(3.0);
        assert_eq!(s.get_or_insert_with(Vec::<f64>::new), &vec![1.0, 2.0, 3.0]);
        // Another type replaces it.
        assert_eq!(*s.get_or_insert_with(|| 7_u32), 7);
        assert_eq!(s.get_or_insert_with(Vec::<f64>::new), &Vec::<f64>::new());
        let c = s.clone();
        assert_eq!(format!("{c:?}"), "ModelScratch(empty)");
        assert_eq!(format!("{s:?}"), "ModelScratch(used)");
    }
}
