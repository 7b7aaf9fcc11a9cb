//! The live instances and FMU states of this library, so that a stale or foreign handle is
//! an error instead of undefined behaviour, for both FMI versions.
//!
//! The handle an importer gets from instantiation is not the instance's address but a
//! number that is never reused in this process; every call looks it up here. A second free,
//! a call after the free, or a handle that this library never made (another FMU's, a
//! random pointer, an FMI 2.0 handle passed to an FMI 3.0 function of the same library) is
//! refused without touching memory: the key holds the type of the instance, unit and ABI
//! both. The lock is held only for the lookup: the standards let different instances run in
//! parallel threads, and one instance is used by one thread at a time, so the pointer found
//! stays valid for the call. FMU states (`fmi2FMUstate`, `fmi3FMUState`) are handles of the
//! same kind: a state freed twice, used after its free, or a junk pointer is refused.

use std::any::TypeId;
use std::collections::HashMap;
use std::ffi::c_void;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, MutexGuard};

use unit_api::CoSimModel;

use crate::{Abi, Instance};

/// Handle number → (the object's type, its address).
type Live = HashMap<usize, (TypeId, usize)>;

static LIVE: Mutex<Option<Live>> = Mutex::new(None);
/// The next handle number; 0 would be the null handle.
static NEXT: AtomicUsize = AtomicUsize::new(1);

fn live() -> MutexGuard<'static, Option<Live>> {
    // A panic while holding the lock cannot leave the map half-changed (one insert or
    // remove), so a poisoned lock is still consistent.
    LIVE.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Register a new instance and return its handle.
pub(crate) fn register<M: CoSimModel, A: Abi>(instance: Box<Instance<M, A>>) -> *mut c_void {
    register_any(instance)
}

/// The instance of a live handle of this unit and ABI; `None` for null, freed or foreign
/// handles.
pub(crate) fn find<M: CoSimModel, A: Abi>(handle: *mut c_void) -> Option<*mut Instance<M, A>> {
    find_any(handle)
}

/// Unregister a live handle and hand back its instance to drop; `None` if the handle is
/// not live (a double free) or not of this unit and ABI.
pub(crate) fn remove<M: CoSimModel, A: Abi>(handle: *mut c_void) -> Option<Box<Instance<M, A>>> {
    remove_any(handle)
}

/// Register any object (an instance, an FMU state) and return its handle: a number never
/// reused in this process, whose key holds the object's type.
pub(crate) fn register_any<T: 'static>(object: Box<T>) -> *mut c_void {
    let handle = NEXT.fetch_add(1, Ordering::Relaxed);
    let address = Box::into_raw(object) as usize;
    live()
        .get_or_insert_with(HashMap::new)
        .insert(handle, (TypeId::of::<T>(), address));
    // The handle is an opaque number that only this module turns back into an object.
    std::ptr::without_provenance_mut(handle)
}

/// The object of a live handle of type `T`; `None` for null, freed, junk or other-typed
/// handles (an instance passed as a state, another unit's state).
pub(crate) fn find_any<T: 'static>(handle: *mut c_void) -> Option<*mut T> {
    let live = live();
    let &(kind, address) = live.as_ref()?.get(&handle.addr())?;
    (kind == TypeId::of::<T>()).then_some(address as *mut T)
}

/// Unregister a live handle of type `T` and hand back its object to drop; `None` if the
/// handle is not live (a double free) or of another type.
pub(crate) fn remove_any<T: 'static>(handle: *mut c_void) -> Option<Box<T>> {
    let mut live = live();
    let map = live.as_mut()?;
    let &(kind, address) = map.get(&handle.addr())?;
    if kind != TypeId::of::<T>() {
        return None;
    }
    map.remove(&handle.addr());
    // SAFETY: registered from Box::into_raw in `register_any` for this type, and removed
    // from the map just now, so no other call can find it again.
    Some(unsafe { Box::from_raw(address as *mut T) })
}
