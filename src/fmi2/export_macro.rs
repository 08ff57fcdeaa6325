//! [`crate::export_fmi2!`]: the macro that gives every function of [`super::export`] its C
//! name in an FMU crate.

/// Exports every FMI 2.0 co-simulation function for the model type given, with its C name.
/// Use it once, in the FMU crate's `lib.rs`.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        /// The exported FMI 2.0 functions (callable in-process from tests).
        pub mod fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use super::*;
            use $crate::fmi2::export as x;
            use $crate::fmi2::ffi::*;
            use $crate::fmi2::{Call, VarType};
            type M = $model;

            /// Not FMI: the modelDescription.xml rendered from the code, for packaging.
            #[no_mangle]
            pub extern "C" fn arcc_model_description() -> *const fmi2Char {
                static TEXT: std::sync::OnceLock<Option<std::ffi::CString>> =
                    std::sync::OnceLock::new();
                x::static_text(&TEXT, $crate::fmi2::description::model_description::<M>)
            }
            /// Not FMI: the documentation page rendered from the code, for packaging.
            #[no_mangle]
            pub extern "C" fn arcc_documentation_html() -> *const fmi2Char {
                static TEXT: std::sync::OnceLock<Option<std::ffi::CString>> =
                    std::sync::OnceLock::new();
                x::static_text(&TEXT, $crate::fmi2::description::documentation_html::<M>)
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const fmi2Char {
                TYPES_PLATFORM.as_ptr()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const fmi2Char {
                VERSION.as_ptr()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                cats: *const fmi2String,
            ) -> fmi2Status {
                x::set_debug_logging::<M>(c, on, n, cats)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                ty: fmi2Type,
                guid: fmi2String,
                res: fmi2String,
                f: *const fmi2CallbackFunctions,
                vis: fmi2Boolean,
                log: fmi2Boolean,
            ) -> fmi2Component {
                x::instantiate::<M>(name, ty, guid, res, f, vis, log)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                x::free_instance::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                td: fmi2Boolean,
                tol: fmi2Real,
                t0: fmi2Real,
                sd: fmi2Boolean,
                t1: fmi2Real,
            ) -> fmi2Status {
                x::setup_experiment::<M>(c, td, tol, t0, sd, t1)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                x::enter_initialization_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                x::exit_initialization_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                x::terminate::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                x::reset::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                x::get::<M, f64>(c, vr, n, v, VarType::Real, |x| x)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                x::get::<M, fmi2Integer>(c, vr, n, v, VarType::Integer, |x| x as fmi2Integer)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                x::get::<M, fmi2Boolean>(c, vr, n, v, VarType::Boolean, |x| {
                    (x != 0.0) as fmi2Boolean
                })
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                _v: *mut fmi2String,
            ) -> fmi2Status {
                x::strings::<M>(c, Call::Get, vr, n)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Real,
            ) -> fmi2Status {
                x::set::<M, f64>(c, vr, n, v, VarType::Real, |x| x)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Integer,
            ) -> fmi2Status {
                x::set::<M, fmi2Integer>(c, vr, n, v, VarType::Integer, f64::from)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Boolean,
            ) -> fmi2Status {
                x::set::<M, fmi2Boolean>(c, vr, n, v, VarType::Boolean, |b| {
                    if b != 0 {
                        1.0
                    } else {
                        0.0
                    }
                })
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                _v: *const fmi2String,
            ) -> fmi2Status {
                x::strings::<M>(c, Call::Set, vr, n)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                x::get_fmu_state::<M>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
            ) -> fmi2Status {
                x::set_fmu_state::<M>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                x::free_fmu_state::<M>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                s: fmi2FMUstate,
                n: *mut usize,
            ) -> fmi2Status {
                x::serialized_size::<M>(c, s, n)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
                b: *mut fmi2Byte,
                n: usize,
            ) -> fmi2Status {
                x::serialize::<M>(c, s, b, n)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                b: *const fmi2Byte,
                n: usize,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                x::deserialize::<M>(c, b, n, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _u: *const fmi2ValueReference,
                _nu: usize,
                _z: *const fmi2ValueReference,
                _nz: usize,
                _dz: *const fmi2Real,
                _dv: *mut fmi2Real,
            ) -> fmi2Status {
                x::unsupported::<M>(c, Call::GetDirectionalDerivative)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _o: *const fmi2Integer,
                _v: *const fmi2Real,
            ) -> fmi2Status {
                x::unsupported::<M>(c, Call::SetRealInputDerivatives)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _o: *const fmi2Integer,
                _v: *mut fmi2Real,
            ) -> fmi2Status {
                x::unsupported::<M>(c, Call::GetRealOutputDerivatives)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                t: fmi2Real,
                h: fmi2Real,
                np: fmi2Boolean,
            ) -> fmi2Status {
                x::do_step::<M>(c, t, h, np)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                x::cancel_step::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Status,
            ) -> fmi2Status {
                x::status::<M, fmi2Status>(c, k, v, |i, k| {
                    (k == fmi2DoStepStatus).then(|| {
                        if i.state == $crate::fmi2::State::StepFailed {
                            fmi2Discard
                        } else {
                            fmi2OK
                        }
                    })
                })
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                x::status::<M, fmi2Real>(c, k, v, |i, k| {
                    (k == fmi2LastSuccessfulTime).then(|| {
                        <M as $crate::fmi2::Model>::last_successful_time_s(i.model())
                            .unwrap_or(i.time_s())
                    })
                })
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                x::status::<M, fmi2Integer>(c, k, v, |_, _| None)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                x::status::<M, fmi2Boolean>(c, k, v, |i, k| {
                    (k == fmi2Terminated)
                        .then(|| <M as $crate::fmi2::Model>::terminated(i.model()) as fmi2Boolean)
                })
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2String,
            ) -> fmi2Status {
                x::status::<M, fmi2String>(c, k, v, |_, k| {
                    (k == fmi2PendingStatus).then(|| c"".as_ptr())
                })
            }
        }
    };
}
