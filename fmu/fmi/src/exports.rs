//! The exported C functions whose signatures both standards share (up to their type names:
//! every instance and FMU state is a `void*`, every real a `double`): each front-end's export
//! macro calls [`export_shared!`](crate::export_shared) with its own names for them.

/// Exports, for the model `$m` and the edition's `Call` enum and status type, the shared
/// functions under the edition's names: the life-cycle transitions (`name = Call => op`), the
/// FMU-state group, freeing and debug logging, and Model Exchange's time, state vectors, event
/// indicators and completed integrator steps (`$boolean` is the edition's Boolean). Expanded
/// inside a front-end's export module (where `Call` and the status type are in scope).
#[macro_export]
macro_rules! export_shared {
    // Getting, setting and freeing an FMU state: the instance's operation on it.
    (@state $m:ty, $status:ty; $name:ident = $call:ident($s:ident: $st:ty) => $op:ident) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: Ptr, $s: $st) -> $status {
            let call = Call::$call;
            let op = |i: &mut _| unsafe { $crate::ops::$op::<$m, Call>(i, call, $s) };
            unsafe { $crate::guard::call::<$m, Call>(c, call, op) }
        }
    };
    (
        $m:ty, $status:ty, $boolean:ty;
        instance: $free_instance:ident, $logging:ident = $loggingc:ident;
        transitions: $($t:ident = $tc:ident => $top:ident),+;
        fmu_state: $get:ident = $getc:ident, $set:ident = $setc:ident, $free:ident = $freec:ident,
            $size:ident = $sizec:ident, $ser:ident = $serc:ident, $de:ident = $dec:ident;
        model_exchange: $time:ident = $timec:ident, $states:ident = $statesc:ident,
            $ind:ident = $indc:ident, $completed:ident = $completedc:ident;
        vectors: $($v:ident = $vc:ident => $vop:ident),+;
    ) => {
        type Ptr = *mut ::std::ffi::c_void;
        use $crate::api as shared_calls;
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $free_instance(c: Ptr) {
            unsafe { shared_calls::free_instance::<$m, Call>(c, stringify!($free_instance)) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $logging(
            c: Ptr,
            on: $boolean,
            n: usize,
            categories: *const *const ::std::ffi::c_char,
        ) -> $status {
            let on = $crate::api::CBool::is_true(on);
            unsafe { shared_calls::set_debug_logging::<$m, _>(c, Call::$loggingc, on, n, categories) }
        }
        $(
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $t(c: Ptr) -> $status {
                unsafe { shared_calls::transition::<$m, _>(c, Call::$tc, $crate::ops::$top) }
            }
        )+
        $crate::export_shared!(@state $m, $status; $get = $getc(s: *mut Ptr) => get_fmu_state);
        $crate::export_shared!(@state $m, $status; $set = $setc(s: Ptr) => set_fmu_state);
        $crate::export_shared!(@state $m, $status; $free = $freec(s: *mut Ptr) => free_fmu_state);
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $size(c: Ptr, s: Ptr, size: *mut usize) -> $status {
            let op = |_: &mut _| unsafe { $crate::ops::serialized_fmu_state_size::<$m, Call>(s, size) };
            unsafe { $crate::guard::call::<$m, Call>(c, Call::$sizec, op) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $ser(c: Ptr, s: Ptr, bytes: *mut u8, size: usize) -> $status {
            let op = |_: &mut _| unsafe { $crate::ops::serialize_fmu_state::<$m, Call>(s, bytes, size) };
            unsafe { $crate::guard::call::<$m, Call>(c, Call::$serc, op) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $de(c: Ptr, bytes: *const u8, size: usize, s: *mut Ptr) -> $status {
            let op = |_: &mut _| unsafe { $crate::ops::deserialize_fmu_state::<$m, Call>(bytes, size, s) };
            unsafe { $crate::guard::call::<$m, Call>(c, Call::$dec, op) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $time(c: Ptr, t: f64) -> $status {
            unsafe { $crate::guard::call::<$m, Call>(c, Call::$timec, |i| $crate::ops::set_time(i, t)) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $states(c: Ptr, x: *const f64, nx: usize) -> $status {
            unsafe { shared_calls::set_continuous_states::<$m, _>(c, Call::$statesc, x, nx) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $ind(c: Ptr, _z: *mut f64, n: usize) -> $status {
            unsafe { shared_calls::get_event_indicators::<$m, _>(c, Call::$indc, n) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $completed(
            c: Ptr,
            _no_set_prior: $boolean,
            enter_event_mode: *mut $boolean,
            terminate_simulation: *mut $boolean,
        ) -> $status {
            let (e, t) = (enter_event_mode, terminate_simulation);
            unsafe { shared_calls::completed_integrator_step::<$m, _, _>(c, Call::$completedc, e, t) }
        }
        $(
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $v(c: Ptr, x: *mut f64, nx: usize) -> $status {
                unsafe { shared_calls::state_vector::<$m, _>(c, Call::$vc, x, nx, $crate::ops::$vop) }
            }
        )+
    };
}

/// The body of a typed getter or setter (`[] call` for a type the FMUs have, `["Type"] call`
/// for one none has): the core's value access, or the refusal of every value reference.
/// `$f` is `get_values` or `set_values`; the arguments follow the core's functions.
#[doc(hidden)]
#[macro_export]
macro_rules! typed_call {
    ([] $m:ty, $call:ident, $f:ident, $c:ident, $($a:ident),*) => {
        $crate::api::$f::<$m, _, _>($c, Call::$call, $($a),*)
    };
    ([$name:literal] $m:ty, $call:ident, $f:ident, $c:ident, $($a:ident),*) => {
        $crate::api::none_of_type::<$m, _, _>($c, Call::$call, $($a),*, $name)
    };
}

/// Exported functions that only hand their arguments on (`name(arguments) -> type = function`):
/// each calls `function::<$m>` with its arguments in order, so a front-end states a C signature
/// once and the core's or its own function does the work.
#[doc(hidden)]
#[macro_export]
macro_rules! forward {
    ($m:ty; $($name:ident($($a:ident: $t:ty),* $(,)?) -> $r:ty = $($f:ident)::+;)*) => { $(
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name($($a: $t),*) -> $r {
            unsafe { $($f)::+::<$m>($($a),*) }
        }
    )* };
}
