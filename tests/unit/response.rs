//! Unit tests of gyrobeam-response, moved out of the crate so that a test build compiles the
//! crate once (its own test harness would compile it a second time at opt-level 2).

/// `crates/response/src/npz.rs`
mod npz {
    #[test]
    fn crc32_of_the_standard_check_string() {
        // The CRC-32/ISO-HDLC check value of "123456789" is 0xCBF43926 (the catalogue of
        // parametrised CRC algorithms).
        assert_eq!(gyrobeam_response::npz::crc32(b"123456789"), 0xCBF4_3926);
    }
}
