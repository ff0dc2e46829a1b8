//! The few functions of the Tcl 8.6 C API (`tcl.h`, `tclDecls.h`) the front end calls,
//! declared by hand. They belong to Tcl's stable public interface, unchanged through the
//! 8.6 series, so no binding is generated at build time. `build.rs` links `libtcl8.6`.

use std::ffi::{c_char, c_int, c_void};

/// `Tcl_Interp` (opaque: only handled through pointers).
#[repr(C)]
pub struct TclInterp {
    _private: [u8; 0],
}

/// `Tcl_Obj` (opaque here: reference counts are left to Tcl, see the callers).
#[repr(C)]
pub struct TclObj {
    _private: [u8; 0],
}

/// `TCL_OK`.
pub const TCL_OK: c_int = 0;
/// `TCL_ERROR`.
pub const TCL_ERROR: c_int = 1;
/// `TCL_GLOBAL_ONLY` (variable flags).
pub const TCL_GLOBAL_ONLY: c_int = 1;
/// `TCL_LEAVE_ERR_MSG` (variable flags).
pub const TCL_LEAVE_ERR_MSG: c_int = 0x200;

/// `Tcl_ObjCmdProc`.
pub type ObjCmdProc = unsafe extern "C" fn(
    client_data: *mut c_void,
    interp: *mut TclInterp,
    objc: c_int,
    objv: *const *mut TclObj,
) -> c_int;

/// `Tcl_CmdDeleteProc`.
pub type CmdDeleteProc = unsafe extern "C" fn(client_data: *mut c_void);

extern "C" {
    /// `void Tcl_FindExecutable(const char *argv0)`: initialises the library (encodings).
    pub fn Tcl_FindExecutable(argv0: *const c_char);
    /// `Tcl_Interp *Tcl_CreateInterp(void)`.
    pub fn Tcl_CreateInterp() -> *mut TclInterp;
    /// `int Tcl_Init(Tcl_Interp *)`: sources `init.tcl` (auto_path, `unknown`, `clock`, ...).
    pub fn Tcl_Init(interp: *mut TclInterp) -> c_int;
    /// `void Tcl_DeleteInterp(Tcl_Interp *)`.
    pub fn Tcl_DeleteInterp(interp: *mut TclInterp);
    /// `Tcl_Command Tcl_CreateObjCommand(interp, name, proc, clientData, deleteProc)`
    /// (the returned token is not needed here).
    pub fn Tcl_CreateObjCommand(
        interp: *mut TclInterp,
        cmd_name: *const c_char,
        proc_: ObjCmdProc,
        client_data: *mut c_void,
        delete_proc: Option<CmdDeleteProc>,
    ) -> *mut c_void;
    /// `int Tcl_EvalEx(interp, script, numBytes, flags)`.
    pub fn Tcl_EvalEx(
        interp: *mut TclInterp,
        script: *const c_char,
        num_bytes: c_int,
        flags: c_int,
    ) -> c_int;
    /// `Tcl_Obj *Tcl_GetObjResult(interp)` (borrowed: owned by the interpreter).
    pub fn Tcl_GetObjResult(interp: *mut TclInterp) -> *mut TclObj;
    /// `void Tcl_SetObjResult(interp, obj)` (takes a reference to `obj`).
    pub fn Tcl_SetObjResult(interp: *mut TclInterp, obj: *mut TclObj);
    /// `Tcl_Obj *Tcl_NewStringObj(const char *bytes, int length)` (reference count 0).
    pub fn Tcl_NewStringObj(bytes: *const c_char, length: c_int) -> *mut TclObj;
    /// `Tcl_Obj *Tcl_NewWideIntObj(Tcl_WideInt wideValue)` (reference count 0).
    pub fn Tcl_NewWideIntObj(value: i64) -> *mut TclObj;
    /// `Tcl_Obj *Tcl_NewDoubleObj(double doubleValue)` (reference count 0).
    pub fn Tcl_NewDoubleObj(value: f64) -> *mut TclObj;
    /// `Tcl_Obj *Tcl_NewListObj(int objc, Tcl_Obj *const objv[])` (reference count 0; takes
    /// a reference to every element).
    pub fn Tcl_NewListObj(objc: c_int, objv: *const *mut TclObj) -> *mut TclObj;
    /// `char *Tcl_GetStringFromObj(Tcl_Obj *, int *length)` (borrowed from the object).
    pub fn Tcl_GetStringFromObj(obj: *mut TclObj, length: *mut c_int) -> *mut c_char;
    /// `Tcl_Obj *Tcl_SetVar2Ex(interp, part1, part2, newValue, flags)` (NULL on error; a
    /// new value with reference count 0 is freed by Tcl when the set fails).
    pub fn Tcl_SetVar2Ex(
        interp: *mut TclInterp,
        part1: *const c_char,
        part2: *const c_char,
        new_value: *mut TclObj,
        flags: c_int,
    ) -> *mut TclObj;
    /// `Tcl_Obj *Tcl_GetVar2Ex(interp, part1, part2, flags)` (borrowed; NULL when unset).
    pub fn Tcl_GetVar2Ex(
        interp: *mut TclInterp,
        part1: *const c_char,
        part2: *const c_char,
        flags: c_int,
    ) -> *mut TclObj;
}
