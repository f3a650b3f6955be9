//! fmi2GetString through the C ABI: the pointer a master gets is a valid C
//! string holding exactly what it set, '%' conversions included (the
//! conformance model has a String parameter, `label`, value reference 0).

use fmi2_example_models::conformance::{self, vr};
use fmi2_master::abi::{load, Inst};
use fmi2_master::import::OK;
use std::ffi::{CStr, CString};

#[test]
fn get_string_pointers_are_valid_c_strings() {
    let u = fmi2_export_testing::unpack_examples("strings")
        .into_iter()
        .find(|u| u.identifier == conformance::IDENTIFIER)
        .expect("the conformance model is an example");
    let api = unsafe { load(&u.so) };
    let i = Inst::new(api, &u, "s");
    let label = CString::new("100% %s %n").unwrap();
    unsafe {
        assert_eq!((i.api.set_string)(i.c, &vr::LABEL, 1, &label.as_ptr()), OK);
        assert_eq!((i.api.enter_initialization_mode)(i.c), OK);
        let mut p = std::ptr::null();
        assert_eq!((i.api.get_string)(i.c, &vr::LABEL, 1, &mut p), OK);
        assert_eq!(CStr::from_ptr(p), label.as_c_str());
    }
}
