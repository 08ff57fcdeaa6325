//! Panic containment at the C ABI: a panic inside an FMU call becomes a message and
//! fmi2Fatal, and its text goes to the FMI logger instead of stderr.
//!
//! This sits on every FMI call, so its fast path is kept to one thread-local access (an
//! `__tls_get_addr` call in a dlopen'ed library) and an inlined `catch_unwind`, which costs
//! nothing until something panics. Everything else is on the panic path.

use std::cell::{Cell, RefCell};
use std::panic::{self, AssertUnwindSafe};
use std::sync::Once;

thread_local! {
    static INSIDE: Cell<bool> = const { Cell::new(false) };
    static MESSAGE: RefCell<Option<String>> = const { RefCell::new(None) };
}

static HOOK: Once = Once::new();

/// Installs, once per process, a panic hook that records panics raised inside [`guarded`]
/// on this thread and hands every other panic to the hook that was there before.
#[cold]
fn install_hook() {
    HOOK.call_once(|| {
        let previous = panic::take_hook();
        panic::set_hook(Box::new(move |info| {
            if INSIDE.with(Cell::get) {
                let at = info
                    .location()
                    .map(|l| format!(" at {}:{}", l.file(), l.line()))
                    .unwrap_or_default();
                let text = payload_text(info.payload());
                MESSAGE.with(|m| *m.borrow_mut() = Some(format!("{text}{at}")));
            } else {
                previous(info);
            }
        }));
    });
}

fn payload_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "panic with a non-string payload".to_string()
    }
}

/// The message of a caught panic: what the hook recorded (with its location), else the
/// payload's text.
#[cold]
#[inline(never)]
fn caught(payload: Box<dyn std::any::Any + Send>) -> String {
    MESSAGE
        .with(|m| m.borrow_mut().take())
        .unwrap_or_else(|| payload_text(payload.as_ref()))
}

/// Runs `f`, turning a panic into `Err(message)`.
#[inline(always)]
pub fn guarded<R>(f: impl FnOnce() -> R) -> Result<R, String> {
    if !HOOK.is_completed() {
        install_hook();
    }
    // One thread-local access per call. INSIDE is const-initialised and has no destructor,
    // so its slot lives as long as this thread, which outlasts this call.
    let inside: *const Cell<bool> = INSIDE.with(|i| i as *const Cell<bool>);
    // SAFETY: see above; the pointer is used on this thread only, within this call.
    let was_inside = unsafe { (*inside).replace(true) };
    let result = panic::catch_unwind(AssertUnwindSafe(f));
    // SAFETY: as above.
    unsafe { (*inside).set(was_inside) };
    match result {
        Ok(r) => Ok(r),
        Err(payload) => Err(caught(payload)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_becomes_its_message() {
        let r: Result<(), String> = guarded(|| panic!("boom {}", 42));
        let msg = r.unwrap_err();
        assert!(msg.starts_with("boom 42"), "{msg}");
        assert_eq!(guarded(|| 7), Ok(7));
    }

    #[test]
    fn nested_guards_restore_the_outer_flag() {
        let r = guarded(|| {
            let inner: Result<(), String> = guarded(|| panic!("inner"));
            assert!(inner.unwrap_err().starts_with("inner"));
            INSIDE.with(Cell::get)
        });
        assert_eq!(r, Ok(true));
        assert!(!INSIDE.with(Cell::get));
    }
}
