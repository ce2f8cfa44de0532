; The boot-to-flash entry (issue 18). UNTESTED ON THE CHIP: TI's assembler is not
; installable on this project's machines.
;
; The boot ROM's "jump to flash" mode branches to 0x33FFF6, two words that must hold a
; branch; F28335.cmd places this file's `codestart` section there (memory BEGIN). The boot
; ROM leaves the watchdog running, which would reset the chip within about 4.4 ms, before
; the C start-up reaches main, so the watchdog is disabled here first: OBJMODE set (28x
; object mode), then WDCR (0x7029) = 0x0068, WDDIS with the check bits 101, under EALLOW.
; Then the C start-up, _c_int00 (the run-time library's entry under both ABIs [U]).
; Sources: ../shared/specs/f28335-bringup.md 1 (boot ROM, watchdog, WDCR values).

        .ref    _c_int00
        .def    code_start

        .sect   "codestart"
        .retain                     ; EABI's linker drops unreferenced sections [U]
code_start:
        LB      watchdog_off        ; a long branch: exactly the two words of BEGIN

        .text
watchdog_off:
        SETC    OBJMODE
        EALLOW
        MOVZ    DP, #0x7029 >> 6    ; WDCR's data page
        MOV     @0x7029, #0x0068    ; @ takes the address's low six bits on that page
        EDIS
        LB      _c_int00
