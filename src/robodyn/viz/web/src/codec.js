// msgpack with MeshCat's typed-array extensions (protocol notes §3): ext 0x12 Uint8Array,
// 0x15 Int32Array, 0x16 Uint32Array, 0x17 Float32Array, little-endian element bytes.
// Each is decoded into a fresh, aligned typed array (never a view into the frame).
import { Decoder, Encoder, ExtensionCodec } from '@msgpack/msgpack';

const extensionCodec = new ExtensionCodec();

function freshBuffer(data) {
  const copy = new ArrayBuffer(data.byteLength);
  new Uint8Array(copy).set(data);
  return copy;
}

function register(type, ArrayType) {
  extensionCodec.register({
    type,
    encode: (value) => (value instanceof ArrayType
      ? new Uint8Array(value.buffer, value.byteOffset, value.byteLength) : null),
    decode: (data) => {
      if (data.byteLength % ArrayType.BYTES_PER_ELEMENT !== 0) {
        throw new Error(`ext ${type}: ${data.byteLength} bytes is not a whole number of elements`);
      }
      return new ArrayType(freshBuffer(data));
    },
  });
}
register(0x12, Uint8Array);
register(0x15, Int32Array);
register(0x16, Uint32Array);
register(0x17, Float32Array);

// One decoder and encoder for the page: building them per message costs more than the
// decoding itself at 1 kHz update rates.
const decoder = new Decoder({ extensionCodec });
const encoder = new Encoder({ extensionCodec });

export function decodeMessage(bytes) {
  return decoder.decode(bytes);
}

export function encodeMessage(value) {
  return encoder.encode(value);
}

export function base64ToBytes(text) {
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i += 1) bytes[i] = binary.charCodeAt(i);
  return bytes;
}
