/* Bare-metal Cortex-M7 layout of the Arm MPS2 AN500 image as qemu-system-arm -M mps2-an500
   models it: 4 MB SSRAM1 at 0 (code and read-only data; "flash" here), 4 MB SSRAM2/3 at
   0x20000000 (data, bss, stack). arm-none-eabi-size of the ELF gives flash = text + data and
   RAM = data + bss (+ the stack reserved below). */
ENTRY(Reset_Handler)

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

STACK_SIZE = 16K;

SECTIONS
{
  .text :
  {
    KEEP(*(.isr_vector))
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH

  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

  . = ALIGN(8);
  __data_load = LOADADDR(.data);
  .data : ALIGN(8)
  {
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(8);
    __data_end = .;
  } > RAM AT > FLASH

  .bss (NOLOAD) : ALIGN(8)
  {
    __bss_start = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(8);
    __bss_end = .;
    end = .;                        /* newlib's _sbrk (nosys): the heap would start here */
  } > RAM

  .stack (NOLOAD) : ALIGN(8)
  {
    . = . + STACK_SIZE;
    __stack_top = .;
  } > RAM
}
