// The one error type of the sharing code: a sentence the page can show as it is.

/** A link, envelope or server answer that cannot be used; `message` is for the user. */
export class ShareError extends Error {
  constructor(message: string) {
    super(message);
    this.name = "ShareError";
  }
}
