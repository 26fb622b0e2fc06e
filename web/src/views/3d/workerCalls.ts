// Calls to a worker that answers each request with its id: the request's
// result, or { id, error }. Answered in any order; a worker that fails rejects
// every call in flight, and the next call starts a fresh worker.

/** A request without its id (each member of a union of requests keeps its own fields). */
type WithoutId<T> = T extends unknown ? Omit<T, "id"> : never;

export class WorkerCalls<Request extends { id: number }, Response extends { id: number }, Answer> {
  private worker: Worker | null = null;
  private nextId = 1;
  private readonly waiting = new Map<number, { resolve: (answer: Answer) => void; reject: (error: Error) => void }>();

  constructor(
    private readonly spawn: () => Worker,
    /** Names the worker in errors, e.g. "the mesh worker". */
    private readonly name: string,
    /** The answer in a response that is not an error. */
    private readonly answer: (response: Exclude<Response, { error: string }>) => Answer,
  ) {}

  call(request: WithoutId<Request>, transfer: Transferable[] = []): Promise<Answer> {
    const worker = this.ensureWorker();
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.waiting.set(id, { resolve, reject });
      worker.postMessage({ ...request, id }, transfer);
    });
  }

  /** Stops the worker; calls in flight reject with `reason`. */
  dispose(reason: string): void {
    this.worker?.terminate();
    this.worker = null;
    for (const { reject } of this.waiting.values()) reject(new Error(reason));
    this.waiting.clear();
  }

  private ensureWorker(): Worker {
    if (this.worker) return this.worker;
    const worker = this.spawn();
    worker.onmessage = (event: MessageEvent<Response>) => {
      const response = event.data;
      const waiting = this.waiting.get(response.id);
      this.waiting.delete(response.id);
      if (!waiting) return;
      if ("error" in response) waiting.reject(new Error(String(response.error)));
      else waiting.resolve(this.answer(response as Exclude<Response, { error: string }>));
    };
    worker.onerror = (event) => {
      event.preventDefault();
      this.dispose(`${this.name} failed: ${event.message || "unknown error"}`);
    };
    this.worker = worker;
    return worker;
  }
}
