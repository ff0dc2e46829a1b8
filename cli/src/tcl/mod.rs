//! A minimal safe binding to the system Tcl 8.6 library: one interpreter per [`Interp`],
//! scripts evaluated with [`Interp::eval`], global variables set and read as strings, and
//! Rust closures registered as Tcl object commands. Everything the front end needs and no
//! more; the declarations are in `ffi.rs`.

mod ffi;

use std::ffi::{c_int, c_void, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr::{self, NonNull};
use std::sync::Once;

/// The result of a Rust command.
pub enum TclResult {
    /// A Tcl list of these words.
    List(Vec<String>),
    /// This string as it is.
    Value(String),
}

/// A Rust command: called with the words after the command name; `Ok` gives the result,
/// `Err` raises a Tcl error with the message.
pub type Command = dyn FnMut(Vec<String>) -> Result<TclResult, String>;

/// A Tcl interpreter (not `Send`: Tcl ties an interpreter to the thread that created it).
pub struct Interp {
    raw: NonNull<ffi::TclInterp>,
}

static LIBRARY_INIT: Once = Once::new();

/// A C string of `s`, or an error naming `what` when `s` holds a NUL byte.
fn c_string(s: &str, what: &str) -> Result<CString, String> {
    CString::new(s).map_err(|_| format!("{what} contains a NUL character"))
}

/// `s` as a new Tcl string object (reference count 0).
fn new_string_obj(s: &str) -> Result<*mut ffi::TclObj, String> {
    let len = c_int::try_from(s.len()).map_err(|_| "string too long for Tcl".to_string())?;
    // SAFETY: `s` is valid for `len` bytes for the duration of the call, and Tcl copies
    // them into the new object.
    Ok(unsafe { ffi::Tcl_NewStringObj(s.as_ptr().cast(), len) })
}

/// A command's result: a Tcl integer when `value` is one as Tcl writes it (`0`, `-3`: an
/// `analyze` status, a count), so that the script's `if {$ok != 0}` need not parse it; its
/// text is the same. A single finite number in Rust's shortest round-trip form (`0.25`,
/// `0.000053402490681533384`: a `nodeDisp`, `getTime`) is a Tcl double of exactly that
/// value, as OpenSees returns it, so that Tcl writes it as OpenSees's scripts see it
/// (`5.3402490681533384e-5`). Any other value is a string.
fn new_value_obj(value: &str) -> Result<*mut ffi::TclObj, String> {
    if let Some(v) = canonical_integer(value) {
        // SAFETY: creating an object has no precondition.
        return Ok(unsafe { ffi::Tcl_NewWideIntObj(v) });
    }
    match shortest_double(value) {
        // SAFETY: creating an object has no precondition.
        Some(v) => Ok(unsafe { ffi::Tcl_NewDoubleObj(v) }),
        None => new_string_obj(value),
    }
}

/// `text` as a finite double when it is the shortest round-trip form Rust writes for it
/// (so the conversion loses nothing, not even the text's meaning: `1e3`, `inf` or ` 1`
/// stay strings).
fn shortest_double(text: &str) -> Option<f64> {
    let v: f64 = text.parse().ok()?;
    (v.is_finite() && v.to_string() == text).then_some(v)
}

/// `text` as an integer when it is written as Tcl writes one: `0`, or an optional `-` and
/// digits without a leading zero (at most 18, so it fits an `i64`).
fn canonical_integer(text: &str) -> Option<i64> {
    let digits = text.strip_prefix('-').unwrap_or(text);
    let canonical = match digits.as_bytes() {
        [b'0'] => text == "0",
        [first, rest @ ..] => {
            *first != b'0' && rest.len() < 18 && digits.bytes().all(|b| b.is_ascii_digit())
        }
        [] => false,
    };
    canonical.then(|| text.parse().ok()).flatten()
}

/// The string of a Tcl object.
///
/// # Safety
/// `obj` must point to a live Tcl object.
unsafe fn obj_string(obj: *mut ffi::TclObj) -> String {
    let mut len: c_int = 0;
    // SAFETY: the caller guarantees `obj` is live; Tcl returns a pointer to its string
    // representation, valid for `len` bytes while the object is unchanged (we copy it
    // before returning).
    let bytes = unsafe { ffi::Tcl_GetStringFromObj(obj, &mut len) };
    if bytes.is_null() || len <= 0 {
        return String::new();
    }
    // SAFETY: Tcl guarantees `bytes` points to `len` initialised bytes (see above).
    let slice = unsafe { std::slice::from_raw_parts(bytes.cast::<u8>(), len as usize) };
    String::from_utf8_lossy(slice).into_owned()
}

/// Calls the boxed [`Command`] behind `client_data` with the command's words.
///
/// # Safety
/// Called by Tcl only, with the `client_data` given to `Tcl_CreateObjCommand` (a leaked
/// `Box<Box<Command>>` that stays alive until [`delete_command`]) and `objc` live objects in
/// `objv`.
unsafe extern "C" fn call_command(
    client_data: *mut c_void,
    interp: *mut ffi::TclInterp,
    objc: c_int,
    objv: *const *mut ffi::TclObj,
) -> c_int {
    // SAFETY: Tcl passes `objc >= 1` live objects (the command name first).
    let objs = unsafe { std::slice::from_raw_parts(objv, objc.max(0) as usize) };
    let words: Vec<String> = objs
        .iter()
        .skip(1)
        // SAFETY: every element of `objv` is a live object for the duration of the call.
        .map(|&o| unsafe { obj_string(o) })
        .collect();
    // SAFETY: `client_data` is the `Box<Command>` leaked in `create_command`, alive until
    // Tcl calls `delete_command`, which it does not do while the command runs; Tcl runs
    // this interpreter on one thread, so no other reference to it exists now.
    let command = unsafe { &mut *client_data.cast::<Box<Command>>() };
    let outcome = catch_unwind(AssertUnwindSafe(|| command(words)))
        .unwrap_or_else(|_| Err("internal error: the command panicked".to_string()));
    let (code, result) = match outcome {
        Ok(TclResult::List(list)) => (ffi::TCL_OK, list_obj(&list)),
        Ok(TclResult::Value(value)) => (ffi::TCL_OK, new_value_obj(&value)),
        Err(message) => (ffi::TCL_ERROR, new_string_obj(&message)),
    };
    match result {
        // SAFETY: `interp` is the live interpreter running this command; `obj` is a new
        // object whose reference Tcl takes.
        Ok(obj) => unsafe { ffi::Tcl_SetObjResult(interp, obj) },
        Err(_) => return ffi::TCL_ERROR,
    }
    code
}

/// A new Tcl list object of `words` (reference count 0).
fn list_obj(words: &[String]) -> Result<*mut ffi::TclObj, String> {
    let elements = words
        .iter()
        .map(|w| new_string_obj(w))
        .collect::<Result<Vec<_>, _>>()?;
    let n = c_int::try_from(elements.len()).map_err(|_| "list too long for Tcl".to_string())?;
    // SAFETY: `elements` holds `n` live objects (reference count 0); the list takes a
    // reference to each.
    Ok(unsafe { ffi::Tcl_NewListObj(n, elements.as_ptr()) })
}

/// Frees the closure of a command when Tcl deletes the command (or the interpreter).
///
/// # Safety
/// Called by Tcl once, with the `client_data` leaked in `create_command`.
unsafe extern "C" fn delete_command(client_data: *mut c_void) {
    // SAFETY: `client_data` came from `Box::into_raw` in `create_command` and Tcl calls
    // the delete procedure exactly once, after the last call of the command.
    drop(unsafe { Box::from_raw(client_data.cast::<Box<Command>>()) });
}

impl Interp {
    /// A new interpreter with Tcl's standard library initialised (`Tcl_Init`: `init.tcl`
    /// is sourced, so `auto_path`, `clock`, `parray`, ... are there as in `tclsh`).
    pub fn new() -> Result<Self, String> {
        LIBRARY_INIT.call_once(|| {
            let exe = std::env::current_exe()
                .ok()
                .and_then(|p| CString::new(p.to_string_lossy().into_owned()).ok());
            let argv0 = exe.as_ref().map_or(ptr::null(), |c| c.as_ptr());
            // SAFETY: `argv0` is NULL or a NUL-terminated string alive during the call
            // (Tcl copies it); called once per process before any interpreter exists.
            unsafe { ffi::Tcl_FindExecutable(argv0) };
        });
        // SAFETY: the library is initialised above; the call has no other precondition.
        let raw = NonNull::new(unsafe { ffi::Tcl_CreateInterp() })
            .ok_or_else(|| "Tcl_CreateInterp failed".to_string())?;
        let interp = Interp { raw };
        // SAFETY: `raw` is the live interpreter just created.
        if unsafe { ffi::Tcl_Init(interp.raw.as_ptr()) } != ffi::TCL_OK {
            return Err(format!("Tcl_Init failed: {}", interp.result()));
        }
        Ok(interp)
    }

    /// The interpreter's current result as a string.
    fn result(&self) -> String {
        // SAFETY: `self.raw` is live; the result object is owned by the interpreter and
        // read before anything else runs in it.
        unsafe { obj_string(ffi::Tcl_GetObjResult(self.raw.as_ptr())) }
    }

    /// Evaluates `script` at the current level (global when called from Rust); the result,
    /// or Tcl's error message.
    pub fn eval(&self, script: &str) -> Result<String, String> {
        let len = c_int::try_from(script.len()).map_err(|_| "script too long".to_string())?;
        // SAFETY: `self.raw` is live and `script` is valid for `len` bytes during the call
        // (an explicit length: no NUL terminator needed).
        let code = unsafe { ffi::Tcl_EvalEx(self.raw.as_ptr(), script.as_ptr().cast(), len, 0) };
        let result = self.result();
        if code == ffi::TCL_OK {
            Ok(result)
        } else {
            Err(result)
        }
    }

    /// Sets the global variable `name` to `value`, verbatim: no quoting or substitution,
    /// so any string (spaces, braces, brackets, `$`) arrives unchanged.
    pub fn set_var(&self, name: &str, value: &str) -> Result<(), String> {
        let cname = c_string(name, "variable name")?;
        let obj = new_string_obj(value)?;
        // SAFETY: `self.raw` is live, `cname` NUL-terminated, `obj` a new object whose
        // reference Tcl takes (or frees when the set fails).
        let set = unsafe {
            ffi::Tcl_SetVar2Ex(
                self.raw.as_ptr(),
                cname.as_ptr(),
                ptr::null(),
                obj,
                ffi::TCL_GLOBAL_ONLY | ffi::TCL_LEAVE_ERR_MSG,
            )
        };
        if set.is_null() {
            Err(self.result())
        } else {
            Ok(())
        }
    }

    /// The value of the global variable `name`, `None` when it does not exist.
    pub fn get_var(&self, name: &str) -> Option<String> {
        let cname = c_string(name, "variable name").ok()?;
        // SAFETY: `self.raw` is live and `cname` NUL-terminated; the returned object is
        // owned by the variable and read at once.
        let obj = unsafe {
            ffi::Tcl_GetVar2Ex(
                self.raw.as_ptr(),
                cname.as_ptr(),
                ptr::null(),
                ffi::TCL_GLOBAL_ONLY,
            )
        };
        // SAFETY: a non-null `obj` is the variable's live value.
        (!obj.is_null()).then(|| unsafe { obj_string(obj) })
    }

    /// Registers `command` as the Tcl command `name` (it lives as long as the command).
    pub fn create_command(
        &self,
        name: &str,
        command: impl FnMut(Vec<String>) -> Result<TclResult, String> + 'static,
    ) -> Result<(), String> {
        let cname = c_string(name, "command name")?;
        let boxed: Box<Box<Command>> = Box::new(Box::new(command));
        let client_data = Box::into_raw(boxed).cast::<c_void>();
        // SAFETY: `self.raw` is live and `cname` NUL-terminated (Tcl copies it);
        // `client_data` is a leaked box that `delete_command` frees exactly once, and
        // `call_command` matches `Tcl_ObjCmdProc`.
        unsafe {
            ffi::Tcl_CreateObjCommand(
                self.raw.as_ptr(),
                cname.as_ptr(),
                call_command,
                client_data,
                Some(delete_command),
            );
        }
        Ok(())
    }
}

impl Drop for Interp {
    fn drop(&mut self) {
        // SAFETY: `self.raw` is live and deleted once here; Tcl calls the delete procedure
        // of every command, freeing their closures.
        unsafe { ffi::Tcl_DeleteInterp(self.raw.as_ptr()) };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_integers_as_tcl_writes_them_become_tcl_integers() {
        for (text, value) in [("0", Some(0)), ("-3", Some(-3)), ("17", Some(17))] {
            assert_eq!(canonical_integer(text), value, "{text}");
        }
        for text in [
            "",
            "-",
            "-0",
            "007",
            "+1",
            "1.0",
            "1e3",
            " 1",
            "0x10",
            "12345678901234567890",
        ] {
            assert_eq!(canonical_integer(text), None, "{text}");
        }
        // the script sees the same text either way
        let interp = Interp::new().unwrap();
        interp
            .create_command("status", |w| Ok(TclResult::Value(w.join(""))))
            .unwrap();
        for text in ["0", "-3", "007", "1.0"] {
            assert_eq!(interp.eval(&format!("status {text}")).unwrap(), text);
        }
        assert_eq!(interp.eval("expr {[status -3] + 1}").unwrap(), "-2");
    }

    #[test]
    fn single_numbers_become_tcl_doubles_written_as_tcl_writes_them() {
        let interp = Interp::new().unwrap();
        interp
            .create_command("value", |w| Ok(TclResult::Value(w.join(" "))))
            .unwrap();
        // Tcl's own rendering of the same doubles (what OpenSees's results print as)
        for (text, tcl) in [
            ("0.000053402490681533384", "5.3402490681533384e-5"),
            ("0.25", "0.25"),
            ("-1.0000000000000007", "-1.0000000000000007"),
            ("1000000000000000000000", "1e+21"),
        ] {
            assert_eq!(
                interp.eval(&format!("value {text}")).unwrap(),
                tcl,
                "{text}"
            );
            assert_eq!(
                interp.eval(&format!("expr {{double({text})}}")).unwrap(),
                tcl
            );
        }
        // not Rust's shortest form of a finite number: the text as it is
        for text in ["0.10", "1e3", "inf", "NaN", "1 2"] {
            assert_eq!(
                interp.eval(&format!("value {text}")).unwrap(),
                text,
                "{text}"
            );
        }
    }

    #[test]
    fn variables_arrive_verbatim() {
        let interp = Interp::new().unwrap();
        let odd = "a {b [c] $d \\ \"e\" } {";
        interp.set_var("v", odd).unwrap();
        assert_eq!(
            interp.eval("string length $v").unwrap(),
            odd.len().to_string()
        );
        assert_eq!(interp.get_var("v").unwrap(), odd);
        assert_eq!(interp.get_var("no_such_variable"), None);
    }

    #[test]
    fn commands_get_words_and_return_lists_or_errors() {
        let interp = Interp::new().unwrap();
        interp
            .create_command("join_words", |w| match w.as_slice() {
                [] => Err("no words".to_string()),
                _ => Ok(TclResult::List(vec![w.join("+"), "x y".to_string()])),
            })
            .unwrap();
        interp
            .create_command("echo_value", |w| Ok(TclResult::Value(w.join(" "))))
            .unwrap();
        assert_eq!(
            interp.eval("join_words 1 {2 3} 4").unwrap(),
            "{1+2 3+4} {x y}"
        );
        assert_eq!(interp.eval("llength [join_words a]").unwrap(), "2");
        // a value is the result as it is, not a one-element list
        assert_eq!(interp.eval("echo_value 1.5 {2 3}").unwrap(), "1.5 2 3");
        assert_eq!(interp.eval("llength [echo_value 1.5 2]").unwrap(), "2");
        assert_eq!(interp.eval("join_words"), Err("no words".to_string()));
        assert_eq!(interp.eval("expr {6 * 7}").unwrap(), "42");
        assert!(interp.eval("expr {").is_err());
    }
}
